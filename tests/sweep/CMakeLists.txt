# helmsman sweep end to end, with a 2-rank MPI run when mpirun exists (tests/sweep/test_sweep.py).
find_program(HELMSMAN_MPIRUN mpirun)
add_test(NAME sweep_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.py $<TARGET_FILE:helmsman> "${HELMSMAN_MPIRUN}")
set_tests_properties(sweep_end_to_end PROPERTIES LABELS "integration;sweep" TIMEOUT 900 RUN_SERIAL TRUE)
