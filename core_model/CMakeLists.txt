# CORE cooperative perception in libtorch. Torch stays out of the public headers
# (pimpl + plain structs); the torch TUs share one precompiled header so each costs
# seconds instead of ~16 s.
coopsim_add_component(NAME core_model
  PUBLIC_DEPS coopsim_common coopsim_dataset
  PRIVATE_DEPS ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_precompile_headers(coopsim_core_model PRIVATE src/torch_pch.hpp)
# Plain C++ sources: loading the ~570 MB torch PCH would cost more than it saves.
set_source_files_properties(
  src/anchors.cpp src/augment.cpp src/bev.cpp src/checkpoint_guard.cpp src/config.cpp src/dataset_source.cpp src/loss_plot.cpp src/message.cpp src/message_wire.cpp src/train_history.cpp
  TARGET_DIRECTORY coopsim_core_model PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
