advat_test(core_test SOURCES rng_test.cc params_test.cc csv_test.cc match_test.cc image_test.cc
                    occupancy_test.cc)
