# Included by CMake right after llama.cpp's project() call (CMAKE_PROJECT_llama.cpp_INCLUDE, set by llm_runtime.sh).
# llama-cpp-python forces llama.cpp's `common` library on, which llmastar never loads; a normal variable set here
# shadows that cache entry inside llama.cpp's directory, so `common` and its HTTP client are not compiled.
set(LLAMA_BUILD_COMMON OFF)
