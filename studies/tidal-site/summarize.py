"""The tidal-site study's table (README.md): energy per direction and power-weighted speeds, from the summaries."""
import json
import os
import sys

out = sys.argv[1]
runs = [("uniform current, ebb as the flood", "energy_uniform.json"),
        ("uniform current, ebb 10 % weaker", "energy_weak_ebb.json"),
        ("1/7 power law, curve against the hub speed", "energy_shear_hub.json"),
        ("1/7 power law, curve against U_PWA", "energy_shear_pwa.json")]
print("| run | energy (MWh/yr) | flood | ebb | capacity factor | U_PWA/U_hub | flood, ebb power-weighted speed (m/s) |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for label, name in runs:
    with open(os.path.join(out, name)) as f:
        j = json.load(f)
    print("| %s | %.1f | %.1f | %.1f | %.3f | %.5f | %.3f, %.3f |" % (
        label, j["annual_energy_MWh"], j["flood_energy_MWh"], j["ebb_energy_MWh"], j["capacity_factor"],
        j["u_pwa_over_hub"], j["flood_u_pwa_mps"], j["ebb_u_pwa_mps"]))
with open(os.path.join(out, "tide_year.txt")) as f:
    print()
    for line in f:
        print("    " + line.rstrip())
