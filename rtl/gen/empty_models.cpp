// empty_models.cpp - the only source of a Verilated model library that holds no model yet
// (rtl/CMakeLists.txt, tva_rtl_models_build()).
namespace tva::rtl {
int empty_models_library() { return 0; }
}  // namespace tva::rtl
