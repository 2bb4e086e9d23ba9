# Build the embedding example against an INSTALLED ftsim (cmake --install build --prefix P):
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=P && cmake --build build-embed
cmake_minimum_required(VERSION 3.22)
project(ftsim_embed LANGUAGES C)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
find_package(ftsim 0.1 REQUIRED)
add_executable(embed embed.c)
target_compile_options(embed PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(embed PRIVATE ftsim::ftsim m)
