#pragma once
// The stated thresholds of the outcome detectors (stability/outcome_monitor), case-file table
// [outcome] (input/case_file; `nappe keys` lists them). Scales: p_ref = rho0 U_max^2 / 2 (= rho0 g H
// with the default U_max = sqrt(2 g H)), e_ref = U_max^2 / 2 (= g H), Delta the particle spacing.
// How the defaults were set (dam break at H/dx = 12, to just past the impact, the paper's scheme
// unless named): the pressure noise of Rusanov diffusion peaks at 0.37 p_ref at the impact, that
// of no density treatment at 1.9 p_ref; the paired share of fluid stays under 10 % with Wendland
// C2 (a kernel free of the pairing instability, Dehnen & Aly 2012) and reaches 20-34 % at
// h = 1.6 dx with the modified Gaussian and the cubic spline; the specific energy of a stable run
// rises by at most 0.4 % of e_ref (the start), 5.4-5.7 % where the lattice pairs.
namespace nappe {

struct OutcomeThresholds {
  double noise_level = 0.5;       // noisy: rms over the fluid of p_i - <p>_i above this x p_ref
  double pairing_distance = 0.5;  // clumped: nearest fluid neighbour closer than this x Delta ...
  double pairing_share = 0.15;    // ... and closer than half its second-nearest, for more than this share of the fluid
  double energy_growth = 0.05;    // energy_growth: (KE + PE)/M above its t = 0 value by this x e_ref
};

}  // namespace nappe
