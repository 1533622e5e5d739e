# The hardware I/O block and its UDP wire protocol (POSIX sockets only).
marlo_add_library(marlo_hardware
  SOURCES marlo_hardware_io.cc marlo_packet.cc udp_socket.cc
  PUBLIC_DEPS marlo_systems)
