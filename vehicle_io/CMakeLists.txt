# vehicle_io/: what connects the runtime to a vehicle. can/ (sp::can): DBC parser and codec,
# counters/checksums, virtual bus and SocketCAN, candump logs; camera/ (sp::camera): frame
# sources (V4L2 device, video file).
add_subdirectory(can)
add_subdirectory(camera)
