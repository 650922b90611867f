# One line per demo: demos/<name>.cpp becomes build/bin/<name>.
cglab_add_demo(stencil_mask)
cglab_add_demo(zfighting)

cglab_write_demo_list()
