# A symbolic domain of your own, run by pabt's executive (docs/writing-a-domain.md):
#   cmake -S examples/office_executive -B build-office-exec -DCMAKE_PREFIX_PATH=/opt/pabt
#   cmake --build build-office-exec && build-office-exec/run_office examples/office_executive/coffee.yaml
cmake_minimum_required(VERSION 3.25)
project(office_executive LANGUAGES CXX)

find_package(pabt 0.1 REQUIRED COMPONENTS executive)

add_executable(run_office run_office.cpp office_binding.cpp)
target_link_libraries(run_office PRIVATE pabt::executive)
