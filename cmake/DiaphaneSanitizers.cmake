# DIAPHANE_SANITIZE=ON builds everything (our code and tests) with AddressSanitizer, LeakSanitizer
# and UndefinedBehaviorSanitizer; any report fails the test that triggered it
# (scripts/run-sanitized-tests.sh sets the runtime options and the suppressions).
option(DIAPHANE_SANITIZE "Build with ASan and UBSan" OFF)
if(DIAPHANE_SANITIZE)
  # -O1 keeps the stack traces readable and the suite fast enough for CI.
  set(_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # GCC 12's flow analysis sees the sanitizers' instrumentation and reports std::regex and
  # std::function internals as maybe-uninitialized (GCC bugs 105562, 105593); the normal build
  # keeps that warning, and ASan/UBSan check the real thing at run time here.
  add_compile_options(${_flags} -O1 -Wno-maybe-uninitialized)
  add_link_options(${_flags})
endif()
