# ASan + UBSan for the dev preset. Applied globally so that every translation unit, including
# the tests, is instrumented consistently.
if(SLAMM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
