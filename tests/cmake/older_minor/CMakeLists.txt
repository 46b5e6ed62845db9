# Asks for the 0.1 series: the installed 0.2 breaks its API (CHANGELOG.md),
# so configuring must fail with both versions named.
cmake_minimum_required(VERSION 3.21)
project(aobest_older_minor_consumer LANGUAGES CXX)
find_package(aobest 0.1 CONFIG REQUIRED)
