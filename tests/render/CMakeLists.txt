# render/: real pixels from the off-screen renderer (headless: OSMesa needs no display).
phplan_test(render_tests scene_test.cpp scene3d_test.cpp png_test.cpp ticks_test.cpp LIBS phplan_render)
# Figures of plans: what plan.png and profiles.png must show.
phplan_test(plan_figures_tests plan_figures_test.cpp spatial_figures_test.cpp LIBS phplan_figures)
if(TARGET paper_figures)
  add_test(NAME render.paper_figures
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:paper_figures> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/paper-figures
                   "-DFILES=fig5_initial.png;fig6_curvature.png;fig7_safety.png;fig8_equal_length.png;optimal.png;optimal_profiles.png"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.cmake)
endif()
