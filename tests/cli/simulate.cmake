# Tests of `mocam simulate` and `mocam plot` (label `cli`); included by tests/cli/CMakeLists.txt.
#   cli.simulate.converges.<stem>   paper-scenario-{1,2}, paper-scenario-2-unicycle-hunter,
#                                 mixed-team-speed-limits, bat-and-hunter-one-moth (a shadower at
#                                 infinity, docs/MATH.md G): status 0, all outputs, `mocam plot`
#   cli.simulate.not_converged                    --t-max 1: status 1, converged false
#   cli.simulate.bad_option.<name>                status 2 and the option named on stderr,
#                                                 nothing created
#   cli.simulate.no_plot, cli.simulate.no_gnuplot, cli.plot.bad_dir
set(MOCAM_SIMULATE_CHECK ${CMAKE_CURRENT_LIST_DIR}/simulate_check.cmake)
set(MOCAM_PAPER_1 ${PROJECT_SOURCE_DIR}/deploy/scenarios/paper-scenario-1.yaml)

# mocam_simulate_test(NAME CASE [FILE f] [ARGS a|b|...] [EXPECTED text])
function(mocam_simulate_test name case)
  cmake_parse_arguments(ARG "" "FILE;ARGS;EXPECTED" "" ${ARGN})
  if(NOT ARG_FILE)
    set(ARG_FILE ${MOCAM_PAPER_1})
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam> -DCASE=${case} -DFILE=${ARG_FILE}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name} "-DARGS=${ARG_ARGS}"
            "-DEXPECTED=${ARG_EXPECTED}" -P ${MOCAM_SIMULATE_CHECK}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()

foreach(stem paper-scenario-1 paper-scenario-2 paper-scenario-2-unicycle-hunter
             mixed-team-speed-limits bat-and-hunter-one-moth)
  mocam_simulate_test(cli.simulate.converges.${stem} converges
    FILE ${PROJECT_SOURCE_DIR}/deploy/scenarios/${stem}.yaml)
endforeach()
mocam_simulate_test(cli.simulate.not_converged not_converged ARGS "--t-max|1")
mocam_simulate_test(cli.simulate.no_plot no_plot)
mocam_simulate_test(cli.simulate.no_gnuplot no_gnuplot)
mocam_simulate_test(cli.plot.bad_dir plot_bad_dir)

# Bad option values: status 2, a message naming the option, nothing created.
mocam_simulate_test(cli.simulate.bad_option.negative_step bad_option
  ARGS "--out|@OUT@|--step|-1" EXPECTED "--step = -1: must be > 0")
mocam_simulate_test(cli.simulate.bad_option.zero_record_interval bad_option
  ARGS "--out|@OUT@|--record-interval|0" EXPECTED "--record-interval = 0: must be > 0")
mocam_simulate_test(cli.simulate.bad_option.nan_t_max bad_option
  ARGS "--out|@OUT@|--t-max|nan" EXPECTED "--t-max")
mocam_simulate_test(cli.simulate.bad_option.t_max_below_step bad_option
  ARGS "--out|@OUT@|--t-max|0.001" EXPECTED "--t-max = 0.001: must be >= integration.step = 0.01")
mocam_simulate_test(cli.simulate.bad_option.not_a_number bad_option
  ARGS "--out|@OUT@|--step|fast" EXPECTED "--step")
mocam_simulate_test(cli.simulate.bad_option.unknown_method bad_option
  ARGS "--out|@OUT@|--method|euler" EXPECTED "--method")
mocam_simulate_test(cli.simulate.bad_option.missing_out bad_option EXPECTED "--out")
mocam_simulate_test(cli.simulate.bad_option.out_not_creatable bad_option
  ARGS "--out|@FILE@/run" EXPECTED "--out = ")
mocam_simulate_test(cli.simulate.bad_option.bad_scenario bad_option
  FILE ${PROJECT_SOURCE_DIR}/tests/scenarios/does-not-exist.yaml
  ARGS "--out|@OUT@" EXPECTED "does-not-exist.yaml: cannot open the scenario file")
