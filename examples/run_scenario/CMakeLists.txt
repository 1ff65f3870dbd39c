# Runs a scenario file with the installed pabt::executive (the run loop, the built-in
# manipulation domain, the Bullet world), as `pabt run` does.
#   cmake -S examples/run_scenario -B build-run -DCMAKE_PREFIX_PATH=<pabt's install prefix>
cmake_minimum_required(VERSION 3.25)
project(run_scenario LANGUAGES CXX)

find_package(pabt 0.1 REQUIRED COMPONENTS executive)

add_executable(run_scenario run_scenario.cpp)
target_link_libraries(run_scenario PRIVATE pabt::executive)
