# Independent oracle tests: phplan's measures and certificates against an MPFR oracle written
# from the mathematics alone (mp_oracle.*). Random families are deterministic; the number of
# curves per certificate family is PHPLAN_ORACLE_CURVES (default 1000), e.g. a long run:
#   PHPLAN_ORACLE_CURVES=100000 ./build/tests/oracle/oracle_tests
# PHPLAN_ORACLE_SEED overrides the base seed.
phplan_test(oracle_tests
  mp_oracle.cpp
  test_oracle_measures.cpp
  test_oracle_certificates.cpp
  test_oracle_separation_exact.cpp
  test_oracle_chains.cpp
  mp_spatial_oracle.cpp
  test_oracle_spatial.cpp
  test_oracle_spatial_separation_exact.cpp
  LIBS phplan_kernel PkgConfig::MPFR)
# GCC 12 reports a false -Wrestrict inside libstdc++'s std::string code inlined here (GCC bug 105329).
target_compile_options(oracle_tests PRIVATE -Wno-restrict)
