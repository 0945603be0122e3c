# libFuzzer harnesses of the input readers (README.md here).  Every build
# compiles each harness with replayMain.cpp into fuzzReplay_<harness> and
# registers ctest fuzz.<harness>.corpusReplay, which runs the committed
# corpus and regression inputs through it.  With CFDDEM_FUZZ (clang, the
# sanitizer build of ./Alltest -sanitize) each harness is also linked with
# libFuzzer as fuzz_<harness>.
set(dragCalcDir ${CMAKE_SOURCE_DIR}/applications/utilities/dragCalc)

function(cfdDemFuzzHarness name)
    set(sources ${name}.cpp ${ARGN})
    add_executable(fuzzReplay_${name} ${sources} replayMain.cpp)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
        list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz.${name}.corpusReplay COMMAND fuzzReplay_${name} ${inputs})
    set_tests_properties(fuzz.${name}.corpusReplay PROPERTIES
        LABELS fuzz ENVIRONMENT OMP_NUM_THREADS=1)
    if(CFDDEM_FUZZ)
        add_executable(fuzz_${name} ${sources})
        target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    endif()
endfunction()

# The harness's libraries, for both executables
function(cfdDemFuzzLink name)
    target_link_libraries(fuzzReplay_${name} PRIVATE ${ARGN})
    if(CFDDEM_FUZZ)
        target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
    endif()
endfunction()

cfdDemFuzzHarness(lbmCase)
cfdDemFuzzLink(lbmCase lbmImb)
cfdDemFuzzHarness(demCase)
cfdDemFuzzLink(demCase dem)
cfdDemFuzzHarness(demState)
cfdDemFuzzLink(demState dem)
cfdDemFuzzHarness(particleCsv)
cfdDemFuzzLink(particleCsv io lbmImb dem)
cfdDemFuzzHarness(lbmCheckpoint)
cfdDemFuzzLink(lbmCheckpoint lbmImb)
# dragCalc's csv command is compiled in from its sources (no library)
find_package(CLI11 CONFIG REQUIRED)
cfdDemFuzzHarness(dragCsv ${dragCalcDir}/csvCommand.cpp
    ${dragCalcDir}/cliInput.cpp ${dragCalcDir}/lawOptions.cpp)
cfdDemFuzzLink(dragCsv correlations seedTable1 powerLawFit CLI11::CLI11)
foreach(t fuzzReplay_dragCsv fuzz_dragCsv)
    if(TARGET ${t})
        target_include_directories(${t} PRIVATE ${dragCalcDir})
    endif()
endforeach()
