# libFuzzer harnesses (issue 9); built only with HOCBS_BUILD_FUZZ=ON and clang.
