# Simplified load-sensitive tire (thesis figure 3.7): peak forces as functions of the vertical load,
#   mu(Fz) = mu_reference + load_sensitivity * (Fz - fz_reference),   F_max = mu(Fz) * Fz,
# combined through a friction ellipse. STAND-IN: the thesis fits a Magic Formula model to TTC data
# for the Hoosier 18.0x6.0 LCO 7in, which is not public; these coefficients are a TTC-like load
# sensitivity with the peak friction calibrated to the thesis baseline's acceleration time and
# skid-pad speed (see README). Replace with a team's own fit through VehicleAssembly.chassis.tire.
source: "stand-in, calibrated to thesis tables 5.5/5.8 baseline"
fz_reference_N: 700.0
mu_x_reference: 1.4957
mu_y_reference: 1.3815
mu_x_load_sensitivity_1pN: -1.5e-4
mu_y_load_sensitivity_1pN: -1.5e-4
