# Warnings and sanitizers for every pabt target (not for third-party code).

add_library(pabt_options INTERFACE)
target_compile_features(pabt_options INTERFACE cxx_std_20)
target_compile_options(pabt_options INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${PABT_WERROR}>:-Werror>)

# GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string` at -O2
# (GCC bug 105651, fixed in GCC 13); it is not about our code, so it is silenced there only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(pabt_options INTERFACE -Wno-restrict)
endif()

if(PABT_SANITIZE)
  # AddressSanitizer + UndefinedBehaviorSanitizer; any report aborts the program, so a test
  # that triggers one fails.
  set(_pabt_san -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(pabt_options INTERFACE ${_pabt_san})
  target_link_options(pabt_options INTERFACE ${_pabt_san})
  # GCC's flow-based -Wmaybe-uninitialized misfires inside libstdc++ when ASan instruments it
  # (std::regex, std::function at -O1). The Release build, without sanitizers, keeps the
  # warning and stays the gate for it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(pabt_options INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()

if(PABT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "pabt: PABT_FUZZ needs clang's libFuzzer: configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ (Debian packages clang, libclang-rt-14-dev)")
  endif()
  # Coverage feedback from every pabt library; the fuzz targets themselves link the fuzzer's
  # main (fuzz/CMakeLists.txt).
  target_compile_options(pabt_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
