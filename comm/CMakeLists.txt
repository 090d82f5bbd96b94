# Middleware: DDS wire types (IDL), participants/readers/writers, QoS table, sample
# validation and the connectivity model. Knows nothing of torch, SUMO or Embree:
# plain structs in, plain structs out. The idlc-generated C types stay private.
idlc_generate(TARGET coopsim_comm_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/coopsim_msgs.idl
  DEFAULT_EXTENSIBILITY final)
coopsim_add_component(NAME comm
  PUBLIC_DEPS coopsim_common
  PRIVATE_DEPS coopsim_comm_idl CycloneDDS::ddsc spdlog::spdlog)
