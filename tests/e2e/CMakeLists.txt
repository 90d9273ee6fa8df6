# The advat executable as a user meets it: exit codes, one-line errors, the files it writes.
# A learner that is not compiled into advat: train, eval and experiment must work for it.
advat_test_plugin(advat_bandit_learner SOURCES bandit_learner.cc)
advat_test(cli_test SOURCES cli_test.cc)
if(TARGET cli_test)
  add_dependencies(cli_test advat advat_bandit_learner advat_sample_plugin advat_wrong_api_plugin advat_no_entry_plugin)
  target_compile_definitions(cli_test PRIVATE
      ADVAT_BIN="$<TARGET_FILE:advat>"
      SAMPLE_PLUGIN="$<TARGET_FILE:advat_sample_plugin>"
      BANDIT_PLUGIN="$<TARGET_FILE:advat_bandit_learner>"
      WRONG_API_PLUGIN="$<TARGET_FILE:advat_wrong_api_plugin>"
      NO_ENTRY_PLUGIN="$<TARGET_FILE:advat_no_entry_plugin>")
  if(TARGET advat_video_testing)  # the experiment's videos
    target_compile_definitions(cli_test PRIVATE ADVAT_HAVE_FFMPEG)
  endif()
endif()
target_link_libraries(advat_bandit_learner PRIVATE advat_core)

# Sweeps: --shard / MPI splits give the one-process tables; a killed sweep loses nothing.
advat_test(sweep_test SOURCES sweep_test.cc)
if(TARGET sweep_test)
  add_dependencies(sweep_test advat)
  target_compile_definitions(sweep_test PRIVATE ADVAT_BIN="$<TARGET_FILE:advat>")
  find_package(MPI COMPONENTS C)
  find_program(ADVAT_MPIRUN mpirun)
  if(MPI_C_FOUND AND ADVAT_MPIRUN)
    target_compile_definitions(sweep_test PRIVATE ADVAT_TEST_MPI)
  endif()
endif()

# `advat nash` on the known-answer games of lab/ (nash_testing.h), and `advat crossplay`, through
# the program.
advat_test(analysis_cli_test SOURCES analysis_cli_test.cc LIBS advat_lab_testing)
if(TARGET analysis_cli_test)
  add_dependencies(analysis_cli_test advat)
  target_compile_definitions(analysis_cli_test PRIVATE ADVAT_BIN="$<TARGET_FILE:advat>")
endif()

# Snapshots, learned targets from checkpoints, eval.csv's general-sum columns and
# `advat population` on a tiny AD-VAT run.
advat_test(population_cli_test SOURCES population_test.cc)
if(TARGET population_cli_test)
  add_dependencies(population_cli_test advat)
  target_compile_definitions(population_cli_test PRIVATE ADVAT_BIN="$<TARGET_FILE:advat>")
endif()

# `advat render --frames` for worlds whose observations are pictures and for those drawn
# through their view hook.
advat_test(render_cli_test SOURCES render_test.cc)
if(TARGET render_cli_test)
  add_dependencies(render_cli_test advat)
  target_compile_definitions(render_cli_test PRIVATE ADVAT_BIN="$<TARGET_FILE:advat>")
  if(TARGET advat_video_testing)
    target_link_libraries(render_cli_test PRIVATE advat_video_testing)
    target_compile_definitions(render_cli_test PRIVATE ADVAT_HAVE_FFMPEG)
  endif()
endif()

# `advat psro` end to end: the documented tables, a mixture eval plays, kill -9 and resume.
advat_test(psro_cli_test SOURCES psro_test.cc)
if(TARGET psro_cli_test)
  add_dependencies(psro_cli_test advat)
  target_compile_definitions(psro_cli_test PRIVATE ADVAT_BIN="$<TARGET_FILE:advat>")
endif()

# Every kind of lab config refused strictly (unknown, duplicate, mistyped, out-of-range keys,
# missing blocks): one line with file:line:column, exit code 2.
advat_test(config_refusals_test SOURCES config_refusals_test.cc)
if(TARGET config_refusals_test)
  add_dependencies(config_refusals_test advat)
  target_compile_definitions(config_refusals_test PRIVATE ADVAT_BIN="$<TARGET_FILE:advat>")
endif()

# Owner locks of run directories, sweep trials and crossplay cells, and a killed sweep's
# trainings dying with it.
advat_test(ownership_test SOURCES ownership_test.cc)
if(TARGET ownership_test)
  add_dependencies(ownership_test advat)
  target_compile_definitions(ownership_test PRIVATE ADVAT_BIN="$<TARGET_FILE:advat>")
endif()
