# The OPV2V dataset layout, both directions: writer (atomic, resumable frames) and
# reader (typed FrameRecords). Own binary PCD codec (no PCL: only the tests link it,
# to check the codec against PCL's reader and writer).
coopsim_add_component(NAME dataset
  PUBLIC_DEPS coopsim_common
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
