#include "model/TransferFunction.h"

namespace diaphane {

TransferFunction TransferFunction::ctSoftTissue() {
  TransferFunction function;
  // Fat and air stay clear; soft tissue is a faint red-brown, contrast-filled vessels and bone
  // become bright and dense.
  function.points = {
      {-200.0, {0.0F, 0.0F, 0.0F, 0.0F}},
      {-20.0, {0.55F, 0.25F, 0.15F, 0.0F}},
      {40.0, {0.80F, 0.40F, 0.30F, 0.03F}},
      {150.0, {0.95F, 0.75F, 0.55F, 0.10F}},
      {300.0, {1.00F, 0.95F, 0.85F, 0.40F}},
      {1000.0, {1.00F, 1.00F, 1.00F, 0.80F}},
  };
  return function;
}

}  // namespace diaphane
