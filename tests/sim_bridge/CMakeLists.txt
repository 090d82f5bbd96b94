coopsim_add_test_suite(NAME sim_bridge LIBS coopsim_sim_bridge pugixml::pugixml)
