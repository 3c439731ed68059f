# HDF5 output, column selection and decimation of helmsman run and helmsman sweep, tools/plot
# on .h5 files (tests/output/test_output.py; h5py from Debian's python3-h5py).
find_program(HELMSMAN_MPIRUN mpirun)
add_test(NAME output_hdf5_end_to_end
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_output.py $<TARGET_FILE:helmsman> "${HELMSMAN_MPIRUN}")
set_tests_properties(output_hdf5_end_to_end PROPERTIES LABELS "integration;output" TIMEOUT 600)
