#!/usr/bin/env python3
"""The thesis' moored OCT (Hacker 2013, §3.4, Tables 3-4, §4.2) as hydrobem case files (model.md §10).

The thesis' body x points upstream; here x points downstream (x here = -x there). Its Table 3 is the system
without the two buoyancy compensation modules (BCMs), about the rotor centre: m 1543.10 kg, G (1.44, 0, 0.15),
B (1.17, 0, 0.04), inertia (337.51, 4435.60, 4187.00) kg m^2, product x-z 408.47 kg m^2. The BCMs (Table 4 and
§3.4.2.3): two cylinders D 0.482 m, L 2.337 m, 162.89 kg/m^3, centred 0.432 m to either side of and 1.7 m above
the hub. "0.57 m forward of the rotor plane" is read as the BCMs' aft ends (their centres 0.57 + L/2 upstream):
that puts the whole system's B 0.45 cm behind G, the nearest reading to the thesis' "0.91 cm in front" (centres
at 0.57 m would put B 50 cm behind). Table 3's displaced volume is not printed: it follows from the stated net
buoyancy of the whole system, 302.82 N (rho 1025 kg/m^3, g 9.81 m/s^2). The result has B 0.609 m above G (the
thesis says 0.5645 m), the residue of its rounded tables. The cable is the thesis' unstated choice: here 100 m
of 12 mm steel wire rope (0.6 kg/m, volume-equivalent diameter 10.5 mm, EA 6 MN, BA for a critically damped
axial mode of its 40 segments) from a fixed point 100 m upstream at hub depth.

Writes cases/*.json: oct_1p6 (1.6 m/s, 41.76 rpm, zero wake, 300 s), oct_rpm_step (41.76 -> 20.37 rpm at 20 s
from the equilibrium), oct_waves (the thesis' JONSWAP Hs 2 m, Tp 7 s, 10 directions, 660 s), and for the
equilibrium table oct_equilibrium (the same rope as a catenary) and oct_bcm_aft_0.5 / _1.0 / _none.
"""
import json
import math
import os

RHO, G = 1025.0, 9.81
HERE = os.path.dirname(os.path.abspath(__file__))

BODY = dict(mass=1543.10, cg=(-1.44, 0.0, 0.15), cb=(-1.17, 0.0, 0.04), ixx=337.51, iyy=4435.60, izz=4187.00, ixz_there=408.47)
BCM = dict(d=0.482, length=2.337, density=162.89, y=0.432, z=1.7, aft_end=-0.57)  # aft end 0.57 m upstream of the rotor plane
NET_BUOYANCY = 302.82


def cylinder_axial_cd(end, length, diameter, skin=0.008):
    """End drag plus skin drag over the wetted area, on the frontal area pi D^2/4 (the thesis' eqs. 88-90)."""
    return end + skin * 4.0 * length / diameter


def system(bcm_shift=0.0, with_bcms=True):
    """Mass, G, inertia about O (products I_xz = int x z dm), V and B of the body with its BCMs moved by bcm_shift (m, +aft)."""
    m0 = BODY["mass"]
    v_bcm = math.pi / 4 * BCM["d"] ** 2 * BCM["length"]
    m_bcm = BCM["density"] * v_bcm
    total_v = (NET_BUOYANCY / G + m0 + 2 * m_bcm) / RHO  # the thesis' whole system, BCMs included
    v0 = total_v - 2 * v_bcm                             # so the system without them
    xc = BCM["aft_end"] - BCM["length"] / 2 + bcm_shift  # BCM centre, x downstream
    parts = [(m0, BODY["cg"], v0, BODY["cb"])]
    if with_bcms:
        for y in (BCM["y"], -BCM["y"]):
            parts.append((m_bcm, (xc, y, BCM["z"]), v_bcm, (xc, y, BCM["z"])))
    m = sum(p[0] for p in parts)
    v = sum(p[2] for p in parts)
    g = [sum(p[0] * p[1][k] for p in parts) / m for k in range(3)]
    b = [sum(p[2] * p[3][k] for p in parts) / v for k in range(3)]
    # Inertia about O: Table 3's (its product x-z has the sign of its x, upstream: here I_xz = -408.47) plus each BCM
    # as a solid cylinder along x about its centre, moved to O.
    ixx, iyy, izz, ixz = BODY["ixx"], BODY["iyy"], BODY["izz"], -BODY["ixz_there"]
    if with_bcms:
        r = BCM["d"] / 2
        own_axial, own_trans = 0.5 * m_bcm * r * r, m_bcm * (3 * r * r + BCM["length"] ** 2) / 12
        for y in (BCM["y"], -BCM["y"]):
            x, z = xc, BCM["z"]
            ixx += own_axial + m_bcm * (y * y + z * z)
            iyy += own_trans + m_bcm * (x * x + z * z)
            izz += own_trans + m_bcm * (x * x + y * y)
            ixz += m_bcm * x * z
    return dict(mass=m, g=g, inertia=dict(xx=ixx, yy=iyy, zz=izz, xy=0.0, xz=ixz, yz=0.0), volume=v, b=b, xc=xc)


def members(s, with_bcms=True):
    out = [
        dict(name="nacelle_forward", end_a_m=[0, 0, 0], end_b_m=[-2.805, 0, 0], diameter_m=0.509, cd_normal=1.2,
             cd_axial=round(cylinder_axial_cd(0.6, 2.805, 0.509), 4), ca_normal=1.0, ca_axial=0.0, strips=20),
        dict(name="nacelle_aft", end_a_m=[0, 0, 0], end_b_m=[0.508, 0, 0], diameter_m=0.508, cd_normal=1.2,
             cd_axial=round(cylinder_axial_cd(0.6, 0.508, 0.508), 4), ca_normal=1.0, ca_axial=0.0, strips=5),
    ]
    if with_bcms:
        for side, y in (("port", BCM["y"]), ("starboard", -BCM["y"])):
            a, b = s["xc"] + BCM["length"] / 2, s["xc"] - BCM["length"] / 2
            out.append(dict(name="bcm_" + side, end_a_m=[round(a, 4), y, BCM["z"]], end_b_m=[round(b, 4), y, BCM["z"]],
                            diameter_m=BCM["d"], cd_normal=1.2, cd_axial=round(cylinder_axial_cd(0.08, BCM["length"], BCM["d"]), 4),
                            ca_normal=1.0, ca_axial=0.0, strips=20))
    return out


def case(bcm_shift=0.0, with_bcms=True, model="lumped-mass"):
    s = system(bcm_shift, with_bcms)
    r4 = lambda v: [round(x, 4) for x in v]
    ea, mu, segments, length = 6.0e6, 0.6, 40, 100.0
    return {
        "schema_version": 1,
        "blade": "../../../blades/snmrec-3m.json",
        "current_speed_mps": 1.6,
        "rotor_speed_rpm": 41.76,
        "time": {"step_s": 0.01, "duration_s": 300.0, "output_every": 10},
        "initial_wake": "zero",
        "body": {
            "mass_kg": round(s["mass"], 3), "center_of_mass_m": r4(s["g"]),
            "inertia_kgm2": {k: round(v, 2) for k, v in s["inertia"].items()},
            "displaced_volume_m3": round(s["volume"], 5), "center_of_buoyancy_m": r4(s["b"]),
            "members": members(s, with_bcms),
            "initial": {"position_m": [0, 0, -20]},
        },
        "mooring": {"lines": [{
            "name": "cable", "model": model, "anchor_m": [-100, 0, -20], "fairlead_m": [-3.03, 0, -0.05],
            "length_m": length, "segments": segments, "diameter_m": 0.0105, "mass_per_length_kgpm": mu, "ea_N": ea,
            "ba_Ns": round(length / segments * math.sqrt(ea * mu), 1), "cd_normal": 1.2, "cd_tangential": 0.008}]},
        "summary": {"window_s": [240, 300]},
    }


def write(name, c):
    with open(os.path.join(HERE, "cases", name + ".json"), "w") as f:
        json.dump(c, f, indent=2)
        f.write("\n")


def main():
    os.makedirs(os.path.join(HERE, "cases"), exist_ok=True)
    write("oct_1p6", case())
    step = case()
    step.update(initial_wake="steady", rotor_speed_rpm={"table": [[0, 41.76], [20, 20.37]], "interpolation": "step"},
                time={"step_s": 0.01, "duration_s": 80.0, "output_every": 5}, summary={"window_s": [60, 80]})
    step["body"]["initial"]["from"] = "equilibrium"
    write("oct_rpm_step", step)
    waves = case()
    waves.update(initial_wake="steady", time={"step_s": 0.01, "duration_s": 660.0, "output_every": 20}, summary={"window_s": [60, 660]},
                 waves={"spectrum": "jonswap", "hs_m": 2, "tp_s": 7, "directions": 10, "spreading_exponent": 24, "frequencies": 40, "seed": 1})
    waves["body"]["initial"]["from"] = "equilibrium"
    write("oct_waves", waves)
    write("oct_equilibrium", case(model="catenary"))
    for shift in (0.5, 1.0):
        write("oct_bcm_aft_%.1f" % shift, case(shift, model="catenary"))
    write("oct_bcm_none", case(with_bcms=False, model="catenary"))
    s = system()
    print("whole system: m %.2f kg, V %.4f m^3, G %s, B %s, B - G %s" % (
        s["mass"], s["volume"], [round(x, 4) for x in s["g"]], [round(x, 4) for x in s["b"]],
        [round(s["b"][k] - s["g"][k], 4) for k in range(3)]))


if __name__ == "__main__":
    main()
