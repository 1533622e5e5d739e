find_package(ZLIB REQUIRED)  # the reference CRC-32 the protocol's own is checked against
marlo_add_test(systems_hardware_test
  SOURCES marlo_hardware_io_test.cc marlo_packet_test.cc udp_socket_test.cc
  DEPS marlo_hardware ZLIB::ZLIB)
