# render/: real pixels from the off-screen renderer (headless: OSMesa needs no display).
phplan_test(render_tests scene_test.cpp png_test.cpp ticks_test.cpp LIBS phplan_render)
