add_library(ILKTools STATIC
  CompileMain.cpp
  DConvMain.cpp
  ModelInfo.cpp
  OptMain.cpp
  PackageBuild.cpp
  RunMain.cpp
  TargetIR.cpp
  TranslateMain.cpp
)
target_link_libraries(ILKTools PUBLIC ILKTarget ILKTaste ILKDConv ILKExport ILKParse
                      ILKPasses)
# ilk-run draws samples with the runtime's generator (ilk/runtime/rng.h).
target_include_directories(ILKTools PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include)
