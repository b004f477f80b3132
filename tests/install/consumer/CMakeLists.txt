# A project outside the tree: finds the installed psfc package and links every exported library.
cmake_minimum_required(VERSION 3.25)
project(psfc_consumer LANGUAGES CXX)
find_package(psfc REQUIRED)
add_executable(psfc-consumer main.cpp)
target_link_libraries(psfc-consumer PRIVATE psfc::io psfc::pso psfc::cdb psfc::eval psfc::run)
