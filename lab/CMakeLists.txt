# The experiment layer (README.md): sweeps, the trial runner, the tables and their
# statistics, cross-play, exploitability, meta-game solvers and tuning, as a library that
# the advat program, Python and out-of-tree programs call. It depends on the core only and
# reaches worlds, policies and learners through the core's registry; NLopt is linked here.
add_library(advat_lab SHARED
  src/stats.cc
  src/trials.cc
  src/runner.cc
  src/claim.cc
  src/report.cc
  src/html_report.cc
  src/experiment.cc
  src/paired.cc
  src/combine.cc
  src/crossplay.cc
  src/exploit.cc
  src/best_response.cc
  src/psro.cc
  src/psro_loop.cc
  src/meta_game.cc
  src/nash.cc
  src/nash_bootstrap.cc
  src/nash_report.cc
  src/population.cc
  src/population_report.cc
  src/tune.cc
  src/tune_search.cc
  src/train.cc
  src/mpi.cc
  src/frames.cc
  src/video.cc
  src/episode_video.cc
)
target_include_directories(advat_lab PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# meta_game.h and nash.h take Eigen matrices, so Eigen is part of the interface.
target_link_libraries(advat_lab PUBLIC advat_core Eigen3::Eigen PRIVATE PkgConfig::NLOPT fmt::fmt)
# The headers are C++20, for the programs that link it too.
target_compile_features(advat_lab PUBLIC cxx_std_20)
set_target_properties(advat_lab PROPERTIES EXPORT_NAME lab)
# MPI is optional: with it, `mpirun -n N advat experiment` splits a sweep over the ranks.
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  target_link_libraries(advat_lab PRIVATE MPI::MPI_C)
  target_compile_definitions(advat_lab PRIVATE ADVAT_HAVE_MPI)
endif()
# Videos are optional too: MP4 with FFmpeg's libraries (H.264 by libx264), GIF with giflib
# (which has no pkg-config file). Without them `--video` says the build has no video support.
option(ADVAT_WITH_VIDEO "Write videos when FFmpeg's libraries or giflib are found" ON)
if(ADVAT_WITH_VIDEO)
  pkg_check_modules(FFMPEG QUIET IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
  find_package(GIF 5 QUIET)
endif()
set(advat_video_mp4 no)
set(advat_video_gif no)
if(FFMPEG_FOUND)
  set(advat_video_mp4 yes)
  target_link_libraries(advat_lab PRIVATE PkgConfig::FFMPEG)
  target_compile_definitions(advat_lab PRIVATE ADVAT_HAVE_FFMPEG)
endif()
if(GIF_FOUND)
  set(advat_video_gif yes)
  target_link_libraries(advat_lab PRIVATE GIF::GIF)
  target_compile_definitions(advat_lab PRIVATE ADVAT_HAVE_GIF)
endif()
message(STATUS "advat videos: MP4 ${advat_video_mp4}, GIF ${advat_video_gif}")
# Videos read back by FFmpeg's decoders, for the tests of what was written.
if(ADVAT_BUILD_TESTS AND FFMPEG_FOUND)
  add_library(advat_video_testing STATIC src/video_testing.cc)
  target_link_libraries(advat_video_testing PUBLIC advat_lab PRIVATE PkgConfig::FFMPEG fmt::fmt)
endif()
add_library(advat::lab ALIAS advat_lab)

# Known-answer games and the certification checks every solver answer must pass, shared by
# the tests here and the `advat nash` end-to-end test in tests/e2e.
if(ADVAT_BUILD_TESTS)
  add_library(advat_lab_testing STATIC src/nash_testing.cc)
  target_link_libraries(advat_lab_testing PUBLIC advat_lab GTest::gtest)
endif()
advat_test(lab_test SOURCES stats_test.cc tune_test.cc trials_test.cc report_test.cc
                            combine_test.cc experiment_test.cc population_test.cc
                            claim_test.cc html_report_test.cc
           LIBS advat_lab)
advat_test(nash_test SOURCES nash_test.cc LIBS advat_lab_testing)
advat_test(video_test SOURCES video_test.cc LIBS advat_lab)
if(TARGET video_test AND FFMPEG_FOUND)
  target_link_libraries(video_test PRIVATE advat_video_testing)
  target_compile_definitions(video_test PRIVATE ADVAT_HAVE_FFMPEG)
endif()
advat_test(psro_test SOURCES psro_test.cc LIBS advat_lab)
# The exploit, tune and psro config checks on the shipped configs, which name the grid world,
# its rewards and opponents and the A3C learner: linked in, as the program links them.
advat_test(config_check_test SOURCES config_check_test.cc
           LIBS advat_lab advat_gridworld advat_rewards advat_opponents advat_a3c)
advat_bench(nash_bench SOURCES ${PROJECT_SOURCE_DIR}/bench/nash_bench.cc LIBS advat_lab)
