# One line per demo: demos/<name>.cpp becomes build/bin/<name>.
cglab_add_demo(stencil_mask)
cglab_add_demo(stencil_ops)
cglab_add_demo(fragment_tests)
cglab_add_demo(depth_buffer)
cglab_add_demo(zfighting)
cglab_add_demo(hidden_line)
cglab_add_demo(double_buffer)
cglab_add_demo(stereo)

cglab_write_demo_list()
