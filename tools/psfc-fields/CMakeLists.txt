# psfc-fields generate|check|draw: procedural fields (psfc::eval generator.hpp), their
# solvability and time limits (planner.hpp), and pictures of them with the planned path. The
# field drawing is psfc-eval's (pictures.cpp), compiled in here too.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_executable(psfc-fields psfc_fields.cpp plan_picture.cpp ${PROJECT_SOURCE_DIR}/tools/psfc-eval/pictures.cpp)
target_include_directories(psfc-fields PRIVATE ${PROJECT_SOURCE_DIR}/tools/psfc-eval)
target_link_libraries(psfc-fields PRIVATE psfc::run psfc::tool_common PkgConfig::CAIRO)
install(TARGETS psfc-fields RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
