# Scalar properties of the coating and of the test set-ups, for intusph-analytic.
name: zhang2012  # the coating of Zhang et al. (2012a; 2012b), as the thesis models it
# Values marked RECONSTRUCTED have no public source for this coating (see
# docs/analytic-model.md); they are physically reasonable defaults, not fitted to the
# thesis's Tables 3.1-3.5. Pass your own file with --coating FILE.yaml (every key optional).
density: 1300             # kg/m^3, dry film / melt. RECONSTRUCTED (typical 1200-1500)
specific_heat: 1500       # J/(kg K). RECONSTRUCTED; used only where phi != 0
gas_molar_mass: 0.030     # kg/mol of the released gas (NH3, H2O, CO2 mix). RECONSTRUCTED
gas_retained: 1.0         # fraction of the converted mass kept in the bubbles (thesis 3.2: all; the
                          # shipped tga_conversion.csv already carries the fitted 0.555, see README)
ambient_pressure: 101325  # Pa
sites_in_plane: 3600      # nucleation sites per 100 mm x 100 mm (60 x 60, thesis 3.5.1)
plane_area: 0.01          # m^2 those sites share (the 100 mm x 100 mm plates)
layers: 10                # nucleation layers through the thickness (36,000 bubbles)
initial_radius_fraction: 0.1  # R0 / S0 of the nuclei. RECONSTRUCTED
shell_factor: printed     # printed (2.11 as the thesis prints it) | reciprocal
temperature_profile: realistic  # upper (linear) | realistic (xi^2) | lower (xi^4), Fig. 3.7
char:                     # conductivity model 4.1-4.7 (Yuan 2009)
  solid_conductivity: 0.5     # W/(m K)
  bubble_diameter: 3.5e-3     # m, fully expanded (4.5)
  gas_emissivity: 1.0         # e of 4.4 (inside the pores). RECONSTRUCTED
fire_side:                # 4.10-4.11, EN 1991-1-2
  convection: 25              # W/(m^2 K)
  emissivity: 0.7             # resultant emissivity at the coating surface
cone:                     # 3.6 (Omrane et al. 2007), coating surface under the cone
  emissivity: 0.9             # RECONSTRUCTED
  convection: 10              # W/(m^2 K). RECONSTRUCTED
  ambient: 20                 # C
  time_shift: 0               # s, 3.6.1: the surface curve moved later by this much
