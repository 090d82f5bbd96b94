# The fuzz targets, named once: the fuzz tree builds fuzz_<name> from <name>_fuzz.cpp
# (CMakeLists.txt here), the release tree's ctest runs each over corpus/<name>/
# (fuzz_tests.cmake).
set(COOPSIM_FUZZ_TARGETS traci_reply dds_sample pcd_reader scenario_manifest net_xml poly_xml)
