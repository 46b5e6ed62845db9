# Asks the installed package for a component it does not have: configuring
# must fail with the component named.
cmake_minimum_required(VERSION 3.21)
project(aobest_missing_component_consumer LANGUAGES CXX)
find_package(aobest CONFIG REQUIRED COMPONENTS warp_drive)
