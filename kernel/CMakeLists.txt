# The geometric kernel: number-type-generic templates (headers) plus the binary64/certified
# entry points. CGAL is confined to clearance_certificate.cpp.
add_library(phplan_kernel STATIC
  hermite.cpp
  dubins.cpp
  measures.cpp
  real_roots.cpp
  nonnegativity.cpp
  curvature_certificate.cpp
  clearance_certificate.cpp
  separation_certificate.cpp
  paper_offset_test.cpp
  ph_chain.cpp)
target_include_directories(phplan_kernel PUBLIC ${CMAKE_SOURCE_DIR}/kernel ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(phplan_kernel PUBLIC CGAL::CGAL PkgConfig::GMPXX PkgConfig::MPFR quadmath)
