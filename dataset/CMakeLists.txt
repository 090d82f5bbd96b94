# The OPV2V dataset layout, both directions: writer (atomic, resumable frames) and
# reader (typed FrameRecords). Own binary PCD codec; PCL is linked for the tests that
# check it against PCL's reader and writer.
coopsim_add_component(NAME dataset
  PUBLIC_DEPS coopsim_common
  PRIVATE_DEPS ${PCL_LIBRARIES} nlohmann_json::nlohmann_json yaml-cpp)
