# `mocam summary BAG` and `mocam plot BAG` refuse what is not a mocam run's bag, with status 2
# and the reason (docs/OUTPUTS.md, "Rebuilding a run from its bag").
#   cmake -DMOCAM=<binary> -DBAG=<a rosbag2 bag of no mocam run> -DOUT=<scratch dir>
#         -P bag_rebuild_check.cmake
cmake_minimum_required(VERSION 3.25)

function(expect status_wanted what)
  execute_process(COMMAND ${MOCAM} ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  string(JOIN " " line mocam ${ARGN})
  string(FIND "${err}" "${what}" at)
  if(NOT status STREQUAL "${status_wanted}" OR at EQUAL -1)
    message(FATAL_ERROR "${line}: expected status ${status_wanted} and '${what}'\n"
                        "status: '${status}'\nstdout:\n${out}\nstderr:\n${err}")
  endif()
endfunction()

file(REMOVE_RECURSE ${OUT})
expect(2 "no topic /mocam/scenario: not the bag of a mocam run" summary ${BAG} --out ${OUT}/a)
expect(2 "no topic /mocam/scenario" plot ${BAG} --out ${OUT}/b)
expect(2 "is a bag: give --out DIR" plot ${BAG})
expect(2 "missing: no such file or directory" summary ${OUT}/missing --out ${OUT}/c)
expect(2 "not a run directory, a trace or a bag" plot ${OUT}/missing)
file(REMOVE_RECURSE ${OUT})
