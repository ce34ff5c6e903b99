#!/usr/bin/env python3
"""Prints the README's table of the measured fits from data/measured/fits.jsonl (which
fit-presets.sh writes): for each material with a published Ngan et al. fit, our error and theirs
under the same error (docs/file-formats.md, "Ngan's error in BRDF space"), Blinn-Phong and Phong,
and the exponents. Usage: data/measured/readme_table.py > table.md"""
import json
import pathlib

def exponent(n):
    return f"{n:,.0f}" if n >= 100 else f"{n:.3g}"


rows = [json.loads(line) for line in (pathlib.Path(__file__).parent / "fits.jsonl").read_text().splitlines()]
fits = {}
for row in rows:
    fits.setdefault(row["source"], {})[row["shading"]] = row

print("| material | Blinn-Phong: ours | Ngan's (N.H) | ours / Ngan's | n ours | n Ngan's | Phong: ours | Ngan's (R.V) | ours / Ngan's |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
ratios_b, ratios_p = [], []
for source in sorted(fits):
    b, p = fits[source]["blinn-phong"], fits[source]["phong"]
    if b["ngan_error"] is None:
        continue
    ratios_b.append(b["error"] / b["ngan_error"])
    ratios_p.append(p["error"] / p["ngan_error"])
    print(f"| {source} | {b['error']:.4g} | {b['ngan_error']:.4g} | {ratios_b[-1]:.3f} | {exponent(b['n'])} | {exponent(b['ngan_n'])} "
          f"| {p['error']:.4g} | {p['ngan_error']:.4g} | {ratios_p[-1]:.3f} |")
print()
print(f"{len(ratios_b)} materials. Ours / Ngan's, Blinn-Phong: at most {max(ratios_b):.3f}, median "
      f"{sorted(ratios_b)[len(ratios_b) // 2]:.3f}; Phong: at most {max(ratios_p):.3f}, median {sorted(ratios_p)[len(ratios_p) // 2]:.3f}.")
