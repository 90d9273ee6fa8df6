advat_test(core_test SOURCES rng_test.cc params_test.cc csv_test.cc match_test.cc image_test.cc
                    picture_test.cc text_table_test.cc
                    occupancy_test.cc allocation_counter_test.cc)
# evaluate(): threads, resuming, stopping (over the fakes); the thread pool under it.
advat_test(evaluate_test SOURCES evaluate_test.cc parallel_test.cc LIBS advat_test_fakes)
