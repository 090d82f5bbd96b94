# Scoring, run store and HTTP API. Must not know torch or Embree: the scorer only
# sees boxes, masks and byte counts, so it can score any method offline or live.
# server -> comm for its one DDS adapter (dds_ingest.hpp: `coopsim server --domain`).
coopsim_add_component(NAME server
  PUBLIC_DEPS coopsim_common coopsim_dataset coopsim_comm
  PRIVATE_DEPS nlohmann_json::nlohmann_json SQLite::SQLite3 PkgConfig::HTTPLIB spdlog::spdlog)
