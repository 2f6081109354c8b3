add_executable(featurelines_cli featurelines.cpp)
set_target_properties(featurelines_cli PROPERTIES OUTPUT_NAME featurelines)
target_link_libraries(featurelines_cli PRIVATE featurelines)
target_compile_options(featurelines_cli PRIVATE ${FEATURELINES_WARNINGS})
include(GNUInstallDirs)
install(TARGETS featurelines_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT program)
install(FILES "${PROJECT_SOURCE_DIR}/docs/featurelines.1"
        DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT program)

# The tool that makes the bundled samples in samples/ from the project's own shapes.
add_executable(make_samples make_samples.cpp)
target_link_libraries(make_samples PRIVATE featurelines featurelines_tools)
target_compile_options(make_samples PRIVATE ${FEATURELINES_WARNINGS})
