# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(hairflow cli_main.cpp)
target_link_libraries(hairflow PRIVATE hf::core CLI11::CLI11 hf_warnings)
target_compile_features(hairflow PRIVATE cxx_std_20)
