#!/usr/bin/env python3
"""Writes tests/fuzz/corpus/<target>/: the seeds of each fuzz target (issue 18).

Seeds are the shipped files a reader takes, and bad inputs like the test suite's (one key or one value
changed). JSON seeds are rewritten so that the files they name resolve from the repository's root, where
the fuzz harness puts its input beside links to blades/, studies/ and tests/; blade seeds name polars cut to
a few rows, and case and study seeds name those blade seeds, so that an execution stays cheap. Run it again after adding a format.
"""
import json
import math
import os
import shutil
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
OUT = os.path.join(ROOT, "tests", "fuzz", "corpus")
FIXTURES = os.path.join(ROOT, "tests", "fuzz", "fixtures")  # small polars, and rotors naming them


def text(path):
    with open(os.path.join(ROOT, path), encoding="utf-8") as f:
        return f.read()


def rooted(path, cheap_blade=False):
    """A JSON file with every relative path it names made relative to the repository's root."""
    src_dir = os.path.dirname(os.path.join(ROOT, path))

    def walk(v):
        if isinstance(v, dict):
            return {k: walk(x) for k, x in v.items()}
        if isinstance(v, list):
            return [walk(x) for x in v]
        if isinstance(v, str) and v and not os.path.isabs(v):
            for prefix in ("", "table:"):
                if v.startswith(prefix) and os.path.exists(os.path.join(src_dir, v[len(prefix):])):
                    target = os.path.relpath(os.path.join(src_dir, v[len(prefix):]), ROOT)
                    if cheap_blade and target.endswith(".json") and target.startswith("blades/"):
                        target = "tests/fuzz/fixtures/" + os.path.basename(target)  # same rotor, small polars
                    return prefix + target
        return v

    return json.dumps(walk(json.loads(text(path)))) + "\n"


def changed(doc, pointer, value):
    """doc (JSON text) with the value at a JSON pointer replaced (None: removed)."""
    j = json.loads(doc)
    keys = [k for k in pointer.split("/")[1:]]
    node = j
    for k in keys[:-1]:
        node = node[int(k)] if isinstance(node, list) else node[k]
    last = keys[-1]
    if isinstance(node, list):
        node[int(last)] = value
    elif value is None:
        node.pop(last, None)
    else:
        node[last] = value
    return json.dumps(j, allow_nan=True) + "\n"


def picks(n, rows):
    """About `rows` indices spread over 0..n-1, both ends kept."""
    if n <= rows:
        return list(range(n))
    return sorted({round(i * (n - 1) / (rows - 1)) for i in range(rows)})


def small_json_polar(path, rows=24, tables=2):
    """A shipped JSON polar cut to a few rows per table: libFuzzer's speed falls with the input's length."""
    j = json.loads(text(path))
    j["tables"] = j["tables"][:tables]
    for t in j["tables"]:
        n = len(t["alpha_deg"])
        idx = picks(n, rows)
        for k, v in t.items():
            if isinstance(v, list) and len(v) == n:
                t[k] = [v[i] for i in idx]
    return json.dumps(j) + "\n"


def small_aerodyn(path, rows=24):
    """An AirfoilInfo v1.01 file cut to its first table and a few of its rows."""
    lines = text(path).splitlines(True)
    out, i = [], 0
    while "NumAlf" not in lines[i]:
        out.append(lines[i].replace(lines[i].split()[0], "1", 1) if "NumTabs" in lines[i] else lines[i])
        i += 1
    n = int(lines[i].split()[0])
    head = [lines[i + 1], lines[i + 2]]
    data = lines[i + 3:i + 3 + n]
    idx = picks(n, rows)
    out.append(lines[i].replace(lines[i].split()[0], str(len(idx)), 1))
    return "".join(out + head + [data[k] for k in idx])


def small_aerodyn13(path, rows=24):
    """A one-table AeroDyn v13 file with a few of its rows."""
    lines = text(path).splitlines(True)
    head, data = lines[:14], [l for l in lines[14:] if l.strip() and l.strip() != "EOT"]
    return "".join(head + [data[k] for k in picks(len(data), rows)] + ["EOT\n"])


SMALL_POLARS = {  # a blade seed's polars, by format, replaced by these fixtures (in tests/fuzz/fixtures/polars)
    ".json": "naca4412_small.json",
    ".csv": "naca63815_re5e5.csv",
    ".dat": "NACA6_0240_small.dat",
    "v13": "DU21_A17_small.dat",
}


def cheap_polars(doc, prefix="tests/fuzz/fixtures/polars/"):
    """A blade file naming SMALL_POLARS: from the repository's root (a seed) or from the fixtures' directory."""
    j = json.loads(doc)
    airfoils = j.get("airfoils", {})
    for a in airfoils.values() if isinstance(airfoils, dict) else airfoils:
        f = a.get("file", "") if isinstance(a, dict) else ""
        ext = os.path.splitext(f)[1]
        if ext == ".dat" and "AirfoilInfo" not in text(f) and "NumTabs" not in text(f):
            ext = "v13"
        if ext in SMALL_POLARS:
            a["file"] = prefix + SMALL_POLARS[ext]
    return json.dumps(j) + "\n"


def seeds():
    s = {}
    # Blade files: the shipped rotors, an optimiser's output, and the bad inputs of test_json_object / cli.
    # Each names small polars of its formats (an execution reads them all).
    blades = {n: cheap_polars(rooted("blades/%s.json" % n)) for n in ("bahaj2007", "nrel5mw", "rm1", "snmrec-3m")}
    s["blade"] = dict(("%s.json" % n, t) for n, t in blades.items())
    s["blade"]["best.json"] = cheap_polars(rooted("studies/rm1-optimize/results/best.json"))
    b = blades["bahaj2007"]
    s["blade"]["bad_duplicate_key.json"] = b.replace('"name":', '"name": "x",\n "name":', 1)
    s["blade"]["bad_trailing_nul.json"] = b + "\0"
    s["blade"]["bad_tilt_89.999999.json"] = changed(b, "/rotor/tilt_deg", 89.999999) if '"tilt_deg"' in b else b.replace('"rotor": {', '"rotor": { "tilt_deg": 89.999999,', 1)
    s["blade"]["bad_missing_polar.json"] = b.replace("naca63815_re5e5.csv", "no_such_polar.csv")
    # Polars, one corpus per format.
    # Polars, one corpus per format, cut to a few rows.
    s["polar_json"] = {
        "naca4412_small.json": small_json_polar("blades/polars/naca44xx/naca4412.json"),
        "snmrec_blend_small.json": small_json_polar("blades/snmrec-3m_airfoils/naca4412_re1.0e6_naca4415_re1.0e6_w0.0205.json"),
    }
    s["polar_json"]["bad_nan.json"] = s["polar_json"]["naca4412_small.json"].replace("[", "[NaN, ", 3)
    s["polar_csv"] = {"naca63815_re5e5.csv": text("blades/bahaj2007/naca63815_re5e5.csv")}
    lines = s["polar_csv"]["naca63815_re5e5.csv"].splitlines(True)
    s["polar_csv"]["bad_row.csv"] = "".join(lines[:5] + ["5,nan,-0.01\n"] + lines[5:])
    s["polar_aerodyn"] = {"NACA6_1000.dat": text("blades/rm1/airfoils/NACA6_1000.dat"),
                          "NACA6_0240_small.dat": small_aerodyn("blades/rm1/airfoils/NACA6_0240.dat")}
    s["polar_aerodyn13"] = {"Cylinder1.dat": text("blades/nrel5mw/airfoils/Cylinder1.dat"),
                            "DU21_A17_small.dat": small_aerodyn13("blades/nrel5mw/airfoils/DU21_A17.dat")}
    s["aerodyn_blade"] = {"MHK_RM1_AeroDyn_Blade.dat": text("blades/rm1/MHK_RM1_AeroDyn_Blade.dat")}
    # Case and study files (cheap rotor), with the one-key changes.
    cases = {}
    for d in ("studies/transients-rm1/cases", "studies/thesis-reproduction/cases", "studies/waves/cases", "tests/moored/cases"):
        for f in sorted(os.listdir(os.path.join(ROOT, d))):
            if f.endswith(".json"):
                cases[f] = rooted(os.path.join(d, f), cheap_blade=True)
    step = cases["c_current_step.json"]
    cases["bad_yaw_twice.json"] = step.replace('"yaw_deg":', '"yaw_deg": 0,\n "yaw_deg":', 1)
    cases["bad_yaw_80.json"] = changed(step, "/yaw_deg", 80)
    cases["bad_steps_1e8.json"] = changed(step, "/time/duration_s", 1e6)
    cases["bad_tp_denormal.json"] = changed(cases["base.json"], "/waves/tp_s", 5e-324) if "base.json" in cases else step
    moored = cases["oct_catenary.json"]
    cases["oct_lumped.json"] = moored.replace('"model": "catenary"', '"model": "lumped-mass", "segments": 10')
    cases["bad_body_mass_0.json"] = changed(moored, "/body/mass_kg", 0)
    cases["bad_line_short.json"] = moored.replace('"length_m": 110', '"length_m": 50')
    s["case"] = cases
    studies = {}
    for f in ("study.json", "energy.json", "no-cavitation.json", "rm1-operating.json"):
        studies[f] = rooted("studies/rm1-optimize/" + f, cheap_blade=True)
    studies["fit.json"] = rooted("studies/thesis-reproduction/fit.json", cheap_blade=True)
    studies["bad_multistart_1e9.json"] = changed(studies["study.json"], "/algorithm/multistart", 10 ** 9) if '"multistart"' in studies["study.json"] else studies["study.json"]
    s["study"] = studies
    # Tables: each reader's header and rows, and a bad row.
    s["motion_table"] = {"motion.csv": "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n"
                         + "".join("%g,%g,0,%g,0,%g,0\n" % (0.5 * i, 0.1 * math.sin(i), 0.05 * i, 2 * math.cos(i)) for i in range(12)),
                         "bad.csv": "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,0,0,0,0\n0,1,0,0,0,0,0\n"}
    s["profile_table"] = {"profile.csv": "z_m,speed_mps\n0,0\n1,1.2\n5,1.6\n10,1.8\n20,2.0\n40,2.1\n",
                          "bad.csv": "z_m,speed_mps\n5,1\n1,2\n"}
    s["resource_table"] = {"probability.csv": "speed_mps,probability\n" + "".join("%.1f,%.3f\n" % (0.2 * i, 0.05) for i in range(1, 21)),
                           "hours.csv": "speed_mps,hours\n0.5,1000\n1,2500\n1.5,3000\n2,1500\n2.5,500\n",
                           "bad.csv": "speed_mps,probability\n1,0.5\n2,1.5\n"}
    s["spectrum_table"] = {"spectrum.csv": "omega_rad_s,density_m2s\n" + "".join("%.3f,%.5f\n" % (0.3 + 0.1 * i, math.exp(-(0.3 + 0.1 * i - 0.9) ** 2 * 10)) for i in range(30))}
    tide_header = "name,speed_deg_per_h,major_mps,minor_mps,inclination_deg,phase_deg\n"
    s["constituent_table"] = {"site.csv": tide_header + "M2,,2.0,0.1,30,45\nS2,30.0,0.7,0.05,32,80\nN2,,0.4,-0.02,28,10\n"
                              "K1,,0.1,0.01,40,200\nMSf,,0.02,0,30,0\nresidual,,0.1,,30,\n",
                              "bad.csv": tide_header + "M2,,1,0,0,0\nm2,,1,2,0,0\nX9,,0.2,0,0,0\nresidual,,0.1,,30,15\n"}
    s["fit_table"] = {"table5_fit.csv": text("studies/thesis-reproduction/data/table5_fit.csv"),
                      "bad.csv": "tsr,cp,ct\n4,0.3,0.6\n\n6,x,0.8\n5,0.4,0.9\n7,0.4\n9,0.4,0.9\n"}
    # An XFoil coordinates file (NACA 0012, 2 × 17 points) and a bad one.
    pts = []
    for i in range(17):
        x = (1 - math.cos(math.pi * i / 16)) / 2
        y = 0.6 * (0.2969 * math.sqrt(x) - 0.126 * x - 0.3516 * x * x + 0.2843 * x ** 3 - 0.1036 * x ** 4)
        pts.append((x, y))
    contour = [(x, y) for x, y in reversed(pts)] + [(x, -y) for x, y in pts[1:]]
    s["airfoil_coordinates"] = {"naca0012.dat": "NACA 0012\n" + "".join("%.6f %.6f\n" % p for p in contour),
                                "bad.dat": "flat\n" + "".join("%g 0\n" % (i / 10) for i in range(11))}
    # XFoil 6.99's polar save file (PACC with CPMIN), as polar xfoil reads it.
    header = ("\n       XFOIL         Version 6.99\n\n Calculated polar for: NACA 4415\n\n"
              " 1 1 Reynolds number fixed          Mach number fixed\n\n"
              " xtrf =   1.000 (top)        1.000 (bottom)\n"
              " Mach =   0.000     Re =     1.000 e 6     Ncrit =   9.000\n\n"
              "  alpha    CL        CD       CDp       CM     Top_Xtr  Bot_Xtr   Cpmin  \n"
              " ------- -------- --------- --------- -------- -------- -------- --------\n")
    rows = "".join("%8.3f %8.4f %9.5f %9.5f %8.4f %8.4f %8.4f %8.4f\n" % (a, 0.45 + 0.11 * a, 0.0065 + 0.0002 * a * a, 0.0015, -0.1, 0.6, 1.0, -0.7 - 0.1 * a)
                   for a in range(0, 12))
    s["xfoil_output"] = {"pacc.txt": header + rows, "no_rows.txt": header}
    s["command_values"] = {n: v for n, v in (("range", "0.5:12.5:0.1"), ("list", "1,2,3.5"), ("one", "7"),
                                             ("power", "power:7"), ("log", "log:0.01"), ("table", "table:profile.csv"),
                                             ("uniform", "uniform"), ("bad_range", "1:0:1"), ("bad_nan", "nan"),
                                             ("bad_big", "1e999"), ("bad_step", "0:1e7:1e-7"))}
    return s


def fixtures():
    polars = {"naca4412_small.json": small_json_polar("blades/polars/naca44xx/naca4412.json"),
              "naca63815_re5e5.csv": text("blades/bahaj2007/naca63815_re5e5.csv"),
              "NACA6_0240_small.dat": small_aerodyn("blades/rm1/airfoils/NACA6_0240.dat"),
              "DU21_A17_small.dat": small_aerodyn13("blades/nrel5mw/airfoils/DU21_A17.dat")}
    files = {"polars/" + n: t for n, t in polars.items()}
    for n in ("bahaj2007", "nrel5mw", "rm1", "snmrec-3m"):
        files[n + ".json"] = cheap_polars(rooted("blades/%s.json" % n), prefix="polars/")
    return files


def write_tree(root, files):
    if os.path.isdir(root):
        shutil.rmtree(root)
    total = 0
    for name, content in sorted(files.items()):
        os.makedirs(os.path.dirname(os.path.join(root, name)), exist_ok=True)
        with open(os.path.join(root, name), "w", encoding="utf-8", newline="") as f:
            f.write(content)
        total += len(content.encode())
    return total


def main():
    write_tree(FIXTURES, fixtures())
    if os.path.isdir(OUT):
        shutil.rmtree(OUT)
    total = 0
    for target, files in sorted(seeds().items()):
        d = os.path.join(OUT, target)
        os.makedirs(d)
        for name, content in sorted(files.items()):
            with open(os.path.join(d, name), "w", encoding="utf-8", newline="") as f:
                f.write(content)
            total += len(content.encode())
    # Every kept finding seeds its target's corpus too (tests/fuzz/regressions/TARGET/*).
    regressions = os.path.join(ROOT, "tests/fuzz/regressions")
    for target in sorted(os.listdir(regressions)) if os.path.isdir(regressions) else []:
        for name in sorted(os.listdir(os.path.join(regressions, target))):
            shutil.copyfile(os.path.join(regressions, target, name), os.path.join(OUT, target, name))
            total += os.path.getsize(os.path.join(OUT, target, name))
    print("%d targets, %.0f kB of seeds in %s" % (len(os.listdir(OUT)), total / 1e3, os.path.relpath(OUT, ROOT)), file=sys.stderr)


if __name__ == "__main__":
    main()
