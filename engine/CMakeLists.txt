# SPDX-License-Identifier: GPL-3.0-or-later
# The Coach engine and the planbase model: Qt6::Core and Eigen only.
add_library(sc_engine STATIC
    action.cpp action.h
    actioncontext.cpp actioncontext.h
    beta22.cpp beta22.h
    betasampling.cpp betasampling.h
    binding.h
    alldifferent.cpp alldifferent.h
    cliquebound.cpp cliquebound.h
    coach.cpp coach.h
    coachmap.cpp coachmap.h
    coachoptions.cpp coachoptions.h
    compiledplan.cpp compiledplan.h
    consistency.cpp consistency.h
    condition.cpp condition.h
    diagnostic.cpp diagnostic.h
    executor.cpp executor.h
    explanation.cpp explanation.h
    expert.cpp expert.h
    field.cpp field.h
    fieldio.cpp fieldio.h
    memory.cpp memory.h
    memoryio.cpp memoryio.h
    memorystore.cpp memorystore.h
    messagetext.cpp messagetext.h
    opponentprofile.cpp opponentprofile.h
    outcome.cpp outcome.h
    passlinecache.cpp passlinecache.h
    planbase.cpp planbase.h
    plantimeline.cpp plantimeline.h
    planbasereader.cpp planbasereader.h
    planbasevalidator.cpp planbasevalidator.h
    planbasewriter.cpp planbasewriter.h
    regionset.cpp regionset.h
    rng.cpp rng.h
    savefile.cpp savefile.h
    simulator.cpp simulator.h
    situation.cpp situation.h
    situationio.cpp situationio.h
    thompsonsampler.cpp thompsonsampler.h
    world.cpp world.h
    xmldocumentreader.cpp xmldocumentreader.h
    xmldocumentwriter.cpp xmldocumentwriter.h
    xmlsource.cpp xmlsource.h
)
add_library(sc::engine ALIAS sc_engine)
target_include_directories(sc_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sc_engine
    PUBLIC Qt6::Core Eigen3::Eigen
    PRIVATE sc::warnings)
target_compile_definitions(sc_engine PUBLIC QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
