# Hand-written Eigen networks for A3C. A plain static library: it registers nothing.
add_library(advat_nn STATIC layers.cc spec.cc network.cc a3c_loss.cc)
target_link_libraries(advat_nn PUBLIC advat_core Eigen3::Eigen yaml-cpp fmt::fmt)
target_include_directories(advat_nn PUBLIC ${PROJECT_SOURCE_DIR}/plugins)

advat_test(nn_test SOURCES nn_test.cc LIBS advat_nn)
# The batched path (B episodes per step): batch-1 bits, episodes side by side, gradients.
advat_test(nn_batch_test SOURCES batch_test.cc LIBS advat_nn)
advat_bench(nn_bench SOURCES ${PROJECT_SOURCE_DIR}/bench/nn_bench.cc LIBS advat_nn)
