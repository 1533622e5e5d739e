# render/: off-screen OpenGL rendering of the robot and terrain (OSMesa, no
# display), log replay and video encoding through the ffmpeg program.
# internal/ holds the OpenGL and OSMesa code; its headers are not installed.
# zlib is only for the PNG encoder; it is present wherever ffmpeg's and
# Mesa's development packages are (Debian package zlib1g-dev).
find_package(ZLIB QUIET)
if(NOT ZLIB_FOUND)
  message(FATAL_ERROR "zlib not found: install the Debian package 'zlib1g-dev'")
endif()

marlo_add_library(marlo_render
  SOURCES
    atomic_file.cc
    bitmap_font.cc
    camera.cc
    ffmpeg_video_writer.cc
    frame_publisher.cc
    height_field_mesh.cc
    image.cc
    log_video.cc
    offscreen_renderer.cc
    png_writer.cc
    render_options.cc
    robot_log.cc
    robot_pose.cc
    stl_reader.cc
    terrain_surface.cc
    triangle_mesh.cc
    internal/gl_api.cc
    internal/gl_mesh.cc
    internal/gl_shader_program.cc
    internal/osmesa_context.cc
  PUBLIC_DEPS
    Eigen3::Eigen
    marlo_plants_model
    marlo_terrain
    marlo_systems
  PRIVATE_DEPS
    PkgConfig::OSMESA
    ZLIB::ZLIB)
