# libFuzzer targets (clang only; RULETA_FUZZ=ON builds every library with coverage
# instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer). Run them with
# scripts/fuzz TARGET SECONDS; tests/fuzz/README.md says what each one checks.
function(ruleta_fuzz_target name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE ruleta_cli ruleta_io)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

foreach(target IN ITEMS pbrt_parser scene_builder ply integrate solve)
  ruleta_fuzz_target(${target} ${target}.cpp)
endforeach()
foreach(format IN ITEMS exr png pfm hdr)
  ruleta_fuzz_target(image_${format} image.cpp)
  target_compile_definitions(fuzz_image_${format} PRIVATE RULETA_FUZZ_DECODER=io::detail::decode_${format})
  target_link_libraries(fuzz_image_${format} PRIVATE OpenEXR::OpenEXR)  # Iex
endforeach()
# The OpenImageIO texture reader, its module source compiled in.
ruleta_fuzz_target(image_texture image_texture.cpp)
target_sources(fuzz_image_texture PRIVATE ${PROJECT_SOURCE_DIR}/src/plugins/oiio_reader.cpp)
target_link_libraries(fuzz_image_texture PRIVATE PkgConfig::OIIO)

add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE ruleta_io PkgConfig::OIIO)
