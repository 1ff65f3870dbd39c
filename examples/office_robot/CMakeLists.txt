# A symbolic PA-BT domain against the installed pabt::core: no world, no geometry.
#   cmake -S examples/office_robot -B build-office -DCMAKE_PREFIX_PATH=<pabt's install prefix>
cmake_minimum_required(VERSION 3.25)
project(office_robot LANGUAGES CXX)

find_package(pabt 0.1 REQUIRED COMPONENTS core)

add_executable(office_robot office_robot.cpp)
target_link_libraries(office_robot PRIVATE pabt::core)
