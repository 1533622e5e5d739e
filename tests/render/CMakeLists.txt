# The PNG test inflates the encoded data with zlib to check the pixels.
find_package(ZLIB REQUIRED)
marlo_add_test(render_test
  SOURCES
    bitmap_font_test.cc
    camera_test.cc
    ffmpeg_video_writer_test.cc
    frame_publisher_test.cc
    height_field_mesh_test.cc
    image_test.cc
    log_video_test.cc
    offscreen_renderer_test.cc
    png_writer_test.cc
    robot_log_test.cc
    robot_pose_test.cc
    stl_reader_test.cc
    triangle_mesh_test.cc
  DEPS
    marlo_render
    marlo_plants_model
    ZLIB::ZLIB
  LABELS
    render)
