coopsim_add_component(NAME common
  PUBLIC_DEPS spdlog::spdlog yaml-cpp Threads::Threads
  PRIVATE_DEPS ZLIB::ZLIB)
