add_executable(calvaria main.cpp)
