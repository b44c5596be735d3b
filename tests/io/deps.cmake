# Extra dependencies of mmocap_test_io: HDF5 writes the allocation-bomb trial (hostile_input_test.cpp), nlohmann-json
# writes sensor maps (roundtrip_test.cpp).
target_include_directories(${MMOCAP_TEST_TARGET} SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(${MMOCAP_TEST_TARGET} PRIVATE ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json)
