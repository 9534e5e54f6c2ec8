# SPDX-License-Identifier: GPL-3.0-or-later
# A project outside HairFlow that uses its installed core: scripts/test.sh installs HairFlow into a
# temporary prefix, builds this against it and checks that it prints 10000 for Fig. 10.
cmake_minimum_required(VERSION 3.21...3.25)
project(HairFlowConsumer LANGUAGES CXX)

find_package(HairFlow CONFIG REQUIRED)

add_executable(hf_consumer main.cpp)
target_link_libraries(hf_consumer PRIVATE HairFlow::core)
