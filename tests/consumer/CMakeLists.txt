# A project outside mfstab, built against an installed mfstab (tests/consumer/test_consumer.sh).
cmake_minimum_required(VERSION 3.25)
project(mfstab_consumer LANGUAGES CXX)
find_package(mfstab 0.1 REQUIRED)
add_executable(verdict verdict.cpp)
target_compile_features(verdict PRIVATE cxx_std_17)
target_link_libraries(verdict PRIVATE mfstab::analysis mfstab::solver)
