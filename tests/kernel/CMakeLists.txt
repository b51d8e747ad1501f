phplan_test(kernel_tests
  bernstein_test.cpp
  ph_quintic_test.cpp
  hermite_test.cpp
  offset_test.cpp
  real_roots_test.cpp
  certificates_test.cpp
  dubins_test.cpp
  ph_chain_test.cpp
  spatial_ph_quintic_test.cpp
  spatial_certificates_test.cpp
  spatial_hermite_test.cpp
  spatial_chain_test.cpp
  spatial_clearance_test.cpp
  spatial_separation_test.cpp
  LIBS phplan_kernel)
