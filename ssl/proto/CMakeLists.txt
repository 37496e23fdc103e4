# SPDX-License-Identifier: GPL-3.0-or-later
# The generated message classes of our own .proto files, without our
# warnings (generated code). Headers are included by their bare names
# ("ssl_vision_wrapper.pb.h"), as protoc writes the imports.
add_library(sc_ssl_proto STATIC
    ssl_vision_detection.proto
    ssl_vision_geometry.proto
    ssl_vision_wrapper.proto
    ssl_referee.proto
    ssl_tracker.proto
)
protobuf_generate(TARGET sc_ssl_proto LANGUAGE cpp)
if(SC_PRECOMPILE_HEADERS)
    target_precompile_headers(sc_ssl_proto PRIVATE <google/protobuf/message.h>
        <google/protobuf/generated_message_reflection.h> <google/protobuf/extension_set.h>
        <google/protobuf/io/coded_stream.h> <google/protobuf/wire_format.h>
        <google/protobuf/reflection_ops.h> <google/protobuf/descriptor.h>)
endif()
target_include_directories(sc_ssl_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(sc_ssl_proto PUBLIC protobuf::libprotobuf)
