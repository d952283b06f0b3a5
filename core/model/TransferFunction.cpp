#include "model/TransferFunction.h"

namespace diaphane {

TransferFunction TransferFunction::ctSoftTissue() {
  TransferFunction function;
  // Fat and air stay clear; soft tissue is a faint red-brown, contrast-filled vessels and bone
  // become bright and dense.
  function.points = {
      {-200.0, {0.0F, 0.0F, 0.0F, 0.0F}},    {-20.0, {0.55F, 0.25F, 0.15F, 0.0F}},
      {40.0, {0.80F, 0.40F, 0.30F, 0.03F}},  {150.0, {0.95F, 0.75F, 0.55F, 0.10F}},
      {300.0, {1.00F, 0.95F, 0.85F, 0.40F}}, {1000.0, {1.00F, 1.00F, 1.00F, 0.80F}},
  };
  return function;
}

TransferFunction TransferFunction::ctBone() {
  TransferFunction function;
  // Everything below cancellous bone stays clear, so the skeleton shows unobstructed.
  function.points = {
      {150.0, {0.90F, 0.82F, 0.70F, 0.0F}},
      {300.0, {0.95F, 0.88F, 0.76F, 0.15F}},
      {700.0, {1.00F, 0.96F, 0.88F, 0.60F}},
      {1500.0, {1.00F, 1.00F, 1.00F, 0.90F}},
  };
  return function;
}

TransferFunction TransferFunction::ctVessels() {
  TransferFunction function;
  // Iodine contrast puts vessels at roughly 150-500 HU: red, brightening towards bone.
  function.points = {
      {100.0, {0.60F, 0.10F, 0.08F, 0.0F}},   {180.0, {0.85F, 0.15F, 0.12F, 0.30F}},
      {350.0, {1.00F, 0.40F, 0.30F, 0.60F}},  {600.0, {1.00F, 0.90F, 0.85F, 0.70F}},
      {1500.0, {1.00F, 1.00F, 1.00F, 0.80F}},
  };
  return function;
}

TransferFunction TransferFunction::ctLung() {
  TransferFunction function;
  // Aerated lung (about -900 to -500 HU) as a faint blue haze; air outside the body, soft
  // tissue and fluid are clear; dense bone stays a little visible for orientation.
  function.points = {
      {-1000.0, {0.00F, 0.00F, 0.00F, 0.0F}}, {-900.0, {0.55F, 0.65F, 0.85F, 0.0F}},
      {-700.0, {0.70F, 0.80F, 1.00F, 0.05F}}, {-500.0, {0.85F, 0.90F, 1.00F, 0.02F}},
      {-300.0, {0.90F, 0.90F, 0.90F, 0.0F}},  {200.0, {0.95F, 0.90F, 0.85F, 0.0F}},
      {600.0, {1.00F, 1.00F, 1.00F, 0.30F}},
  };
  return function;
}

TransferFunction TransferFunction::mrDefault() {
  TransferFunction function;
  function.points = {
      {0.0, {0.00F, 0.00F, 0.00F, 0.0F}},
      {100.0, {0.30F, 0.30F, 0.35F, 0.0F}},
      {400.0, {0.80F, 0.75F, 0.70F, 0.10F}},
      {1000.0, {1.00F, 1.00F, 1.00F, 0.40F}},
  };
  return function;
}

}  // namespace diaphane
