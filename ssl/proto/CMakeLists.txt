# SPDX-License-Identifier: GPL-3.0-or-later
# The generated message classes of our own .proto files, without our
# warnings (generated code). Headers are included by their bare names
# ("ssl_vision_wrapper.pb.h"), as protoc writes the imports.
add_library(sc_ssl_proto STATIC
    ssl_vision_detection.proto
    ssl_vision_geometry.proto
    ssl_vision_wrapper.proto
    ssl_referee.proto
)
protobuf_generate(TARGET sc_ssl_proto LANGUAGE cpp)
target_include_directories(sc_ssl_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(sc_ssl_proto PUBLIC protobuf::libprotobuf)
