# Off-screen figures (docs/render.md): a 2D scene drawn by OpenGL core profile through OSMesa,
# text by FreeType, PNG by libpng. Independent of the kernel and planner.
#
# OSMesa alone provides the GL context and the GL entry points: never link libGL or libOpenGL
# here, or the GL calls go through glvnd to no context and nothing draws.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

add_library(phplan_render STATIC
  scene.cpp
  scene3d.cpp
  ticks.cpp
  tessellate.cpp
  mesh.cpp
  mesh3d.cpp
  text.cpp
  rasterize.cpp
  gl_functions.cpp
  osmesa_context.cpp
  png.cpp)
target_include_directories(phplan_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phplan_render PRIVATE PkgConfig::OSMESA PkgConfig::FREETYPE PkgConfig::LIBPNG)

# Figures of plans (plan.png, profiles.png, the paper's Figs. 5-8): the planner's reports drawn
# as scenes.
add_library(phplan_figures STATIC plan_figures.cpp spatial_figures.cpp)
target_link_libraries(phplan_figures PUBLIC phplan_render phplan_planner)
