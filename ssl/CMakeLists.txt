# SPDX-License-Identifier: GPL-3.0-or-later
# The Coach in a real SSL game: the league's vision and referee messages
# (our own .proto files, same wire format), log files, the world model and
# the live Coach cycle. Sits between the engine (which knows nothing of
# protobuf or networks) and the apps.
find_package(Protobuf REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Network)

add_subdirectory(proto)

add_library(sc_ssl STATIC
    bytesource.cpp bytesource.h
    logformat.h
    logreader.cpp logreader.h
    logtimeline.cpp logtimeline.h
    logwriter.cpp logwriter.h
    refereestate.cpp refereestate.h
    gamestatetracker.cpp gamestatetracker.h
    visionfilter.cpp visionfilter.h
    visionmerger.cpp visionmerger.h
    worldmodel.cpp worldmodel.h
    livecoach.cpp livecoach.h
    fieldturn.h
    frame.h
    framepump.cpp framepump.h
    replay.cpp replay.h
    livesession.cpp livesession.h
)
add_library(sc::ssl ALIAS sc_ssl)
sc_precompile(sc_ssl <google/protobuf/message.h> <google/protobuf/repeated_field.h> <QObject>)
target_include_directories(sc_ssl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sc_ssl
    PUBLIC sc::engine sc_ssl_proto Qt6::Network
    PRIVATE ZLIB::ZLIB sc::warnings)
