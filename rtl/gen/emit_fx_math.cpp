// emit_fx_math.cpp - section "fx_math" of tva_cfg_pkg (see sv_emitter.hpp): the internal word
// lengths and constants of hls/alloc/fx_math.hpp that the set-up's reciprocal and exps
// (rtl/setup/tva_setup.sv) need, and the two ROM modules (2^(k/64) and the reciprocal seed) as
// generated case tables.
#include "alloc/config.hpp"
#include "alloc/fx_math.hpp"
#include "sv_emitter.hpp"

namespace tva::rtlgen {

void emit_fx_math(SvEmitter& e) {
  namespace f = hls::fxm;
  e.section("fx_math");
  e.int_param("FxRomBits", f::kRomBits, "address bits of the 2^(k/64) and seed ROMs");
  e.fixed_type<f::Exp2RomT>("Exp2Rom", "2^(k/64) (ROM tva_fx_exp2_rom) and 2^f");
  e.fixed_type<f::RecipSeedT>("RecipSeed", "1 / (1 + (k + 0.5)/64) (ROM tva_fx_recip_seed_rom)");

  e.comment("exp2_frac: t = (f - k/64) ln 2, t^2, t^3/6, e^t, ROM x e^t");
  e.fixed_type<f::Ln2T>("Ln2");
  e.raw("Ln2Raw", f::Ln2T::width, f::kLn2Raw, "ln 2");
  e.fixed_type<f::SixthT>("Sixth");
  e.raw("SixthRaw", f::SixthT::width, f::kSixthRaw, "1/6");
  e.fixed_type<f::Exp2TT>("Exp2T", "t, AC_RND, wrap");
  e.fixed_type<f::Exp2T2T>("Exp2T2", "t^2, AC_RND, wrap");
  e.fixed_type<f::Exp2T3T>("Exp2T3", "t^3 / 6, AC_RND, wrap");
  e.fixed_type<f::Exp2PolyT>("Exp2Poly", "1 + t + t^2/2 + t^3/6, AC_RND, wrap");
  e.fixed_type<f::Exp2ProdT>("Exp2Prod", "ROM x polynomial, AC_RND, wrap");

  e.comment("exp_neg / exp_small");
  e.fixed_type<f::Log2eT>("Log2e");
  e.raw("Log2eRaw", f::Log2eT::width, f::kLog2eRaw, "log2(e)");
  e.int_param("ExpZF", f::kExpZF, "fraction bits of z = x log2(e)");
  e.int_param("ExpNegZGuard", f::kExpNegZGuard, "integer bits of -z beyond those of y");
  e.int_param("ExpNegWideI", f::kExpNegWideI, "integer bits of exp_neg's shift word");
  e.int_param("ExpSmallZI", f::kExpSmallZI, "integer bits of z in exp_small (signed)");
  e.int_param("ExpSmallWideI", f::kExpSmallWideI, "integer bits of exp_small's shift word");
  e.int_param("ExpWideGuard", f::kExpWideGuard, "extra fraction bits of the shift words");

  e.comment("recip: Newton-Raphson");
  e.fixed_type<f::RecipNrT>("RecipNr", "y, AC_RND, AC_SAT");
  e.fixed_type<f::RecipCorrT>("RecipCorr", "m y and 2 - m y, AC_RND, AC_SAT");
  e.int_param("RecipNewtonSteps", f::kRecipNewtonSteps);

  e.rom_module("tva_fx_exp2_rom", "2^(k/64), k = 0..63, Exp2Rom format (hls/alloc/fx_math.hpp kExp2Rom)",
               f::kRomBits, f::Exp2RomT::width, f::kExp2Rom);
  e.rom_module("tva_fx_recip_seed_rom",
               "1 / (1 + (k + 0.5)/64), k = 0..63, RecipSeed format (hls/alloc/fx_math.hpp kRecipSeedRom)",
               f::kRomBits, f::RecipSeedT::width, f::kRecipSeedRom);
}

}  // namespace tva::rtlgen
