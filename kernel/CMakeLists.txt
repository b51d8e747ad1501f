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
  separation_exact.cpp
  paper_offset_test.cpp
  ph_chain.cpp
  spatial_certificates.cpp
  spatial_hermite.cpp
  spatial_chain.cpp
  spatial_clearance.cpp
  spatial_separation.cpp)
add_library(phplan::kernel ALIAS phplan_kernel)
# Position-independent: it is linked into the Python module (and may be into users' shared
# libraries).
set_target_properties(phplan_kernel PROPERTIES EXPORT_NAME kernel POSITION_INDEPENDENT_CODE ON)
# In the tree, sources include headers by bare name; users include <phplan/name.h>.
target_include_directories(phplan_kernel PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<BUILD_INTERFACE:${PHPLAN_GENERATED_INCLUDE}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(phplan_kernel PUBLIC CGAL::CGAL PkgConfig::GMPXX PkgConfig::MPFR quadmath)
# Code that instantiates the interval templates of the headers needs strict IEEE semantics too.
target_compile_options(phplan_kernel PUBLIC -frounding-math)
target_compile_features(phplan_kernel PUBLIC cxx_std_20)
install(TARGETS phplan_kernel EXPORT phplanTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The public surface (docs/library.md). real_roots.h, nonnegativity.h, curve_piece.h, offset.h,
# curvature_limit.h, chain_combine.h, zone_distance.h, clearance_search.h, separation_search.h and
# separation_exact.h are internals of the certificates and stay private.
phplan_public_headers(number.h bernstein.h ph_quintic.h zone.h hermite.h measures.h dubins.h certificates.h ph_chain.h
                      spatial_ph_quintic.h spatial_certificates.h spatial_hermite.h spatial_chain.h prism.h
                      spatial_clearance.h spatial_separation.h)
