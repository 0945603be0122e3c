#!/usr/bin/env python3
"""Sensitivity studies of the seed paper's Sec. 4 (its Figures 3 and 4).

    runSensitivity.py [--study domain|grid|both] [--quick] [--out DIR]

Porosity 0.80 (on d_h = 0.85 d), d = 2 mm, hydraulic gradient 0.001, as the seed:
  domain  0.02 x 0.08, 0.04 x 0.08, 0.02 x 0.16, 0.04 x 0.16 m (H x L) at
          0.1 mm, particle count in proportion to the area (144 per 0.02 x 0.08)
  grid    d/h = 5, 10, 20, 25, 40 (h = 0.4, 0.2, 0.1, 0.08, 0.05 mm) on one
          0.02 x 0.08 packing of 144 disks
Each: the average force per particle and the error of the total against A dP
(the seed's measure), and also the inlet velocity, which the force balance
does not constrain: its change with h is the resolution error of the drag
data that the laws are judged against.

Writes DIR/sensitivity.csv, DIR/report.md, DIR/plots/fig03_domainSize.png,
fig04_gridSize.png (all-or-nothing).  --quick: the two coarsest grids and the
two smallest domains at 0.2 mm (a check of the script, not a result).
Exit: 0 all within 1 % of A dP, 3 written but a case outside, 1 tool failure.
"""
import argparse
import csv
import os
import shutil
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'common'))
from lbmRuns import (ROOT, MAGIC, LENGTH, HEIGHT, RHO, G, caseDict, runCase, stateText,  # noqa: E402
                     demPack, tool, publish, verdict, commandLine)

PROG = 'runSensitivity'
D = 0.002
GRADIENT = 0.001
N_BASE = 144                          # seed Table 1, porosity 0.80, d = 2 mm
DOMAINS = [(0.02, 0.08), (0.04, 0.08), (0.02, 0.16), (0.04, 0.16)]   # H x L, seed Sec. 4
GRID_RATIOS = [5, 10, 20, 25, 40]     # d/h, seed Sec. 4


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--study', choices=['domain', 'grid', 'both'], default='both')
    ap.add_argument('--quick', action='store_true')
    ap.add_argument('--max-steps', type=int, default=200000)
    ap.add_argument('--tolerance', type=float, default=0.01)
    ap.add_argument('--seed', type=int, default=11, help='packing seed')
    ap.add_argument('--out', default=None)
    ap.add_argument('--resume', action='store_true',
                    help='reuse finished runs of identical cases in OUT-runs/')
    ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'bin'))
    a = ap.parse_args()
    outDir = os.path.abspath(a.out or os.path.join(HERE, 'results-quick' if a.quick else 'results'))
    lbm, pack = tool(a.bin, 'lbmImb2D', PROG), tool(a.bin, 'demPack', PROG)
    runs = outDir + '-runs'
    if os.path.exists(runs) and not a.resume:
        shutil.rmtree(runs)
    os.makedirs(runs, exist_ok=True)

    cases = []
    if a.study in ('domain', 'both'):
        domains = DOMAINS[:2] if a.quick else DOMAINS
        for H, L in domains:
            cases.append(('domain', H, L, 2e-4 if a.quick else 1e-4))
    if a.study in ('grid', 'both'):
        ratios = GRID_RATIOS[:2] if a.quick else GRID_RATIOS
        for r in ratios:
            cases.append(('grid', HEIGHT, LENGTH, D / r))

    t0 = time.time()
    rows, done = [], {}
    for k, (study, H, L, h) in enumerate(cases):
        N = round(N_BASE * H * L / (HEIGHT * LENGTH))
        # one packing per domain, shared by all grids: clear of the ends by
        # 2 cells of the coarsest grid
        packing = os.path.join(runs, 'packing_%gx%g.csv' % (H, L))
        if not os.path.exists(packing):
            demPack(pack, packing, PROG, count=N, d=D, length=L, height=H, seed=a.seed,
                    endGap=2.5 * D / min(GRID_RATIOS))
        label = '%s H=%g L=%g h=%g' % (study, H, L, h)
        print('[%d/%d] %s: %d disks, d/h = %g' % (k + 1, len(cases), label, N, D / h), flush=True)
        # the seed's 0.02 x 0.08 domain at 0.1 mm is in both studies: run once
        runDir = os.path.join(runs, '%gx%g_h%g' % (H, L, h))
        if runDir not in done:
            case = caseDict(GRADIENT, packing, h, os.path.join(runDir, 'out'), a.max_steps,
                            length=L, height=H)
            done[runDir] = runCase(lbm, case, runDir, label, PROG, a.resume)
        s = done[runDir]
        AdP = H * RHO * G * GRADIENT * L
        err = s['totalForce_N_per_m'] / AdP - 1
        rows.append({'study': study, 'height_m': H, 'length_m': L, 'spacing_m': h,
                     'd_over_h': D / h, 'N': N, 'porosity': s['porosity'],
                     'porosity_lattice': s['porosityLattice'],
                     'total_N_per_m': s['totalForce_N_per_m'], 'AdP_N_per_m': AdP,
                     'error': err, 'force_per_particle_N_per_m': s['totalForce_N_per_m'] / N,
                     'analytic_per_particle_N_per_m': AdP / N,
                     'inlet_velocity_m_s': s['inletVelocity_m_s'], 'steps': s['steps'],
                     'tau': s['lattice']['tau'], 'dt_s': s['lattice']['dt_s'],
                     'wall_s': s['driverWall_s'], 'state': stateText(s)})
        print('    %s after %d steps (%.0f s): F/(A dP) - 1 = %+.3f %%, U = %.4g m/s'
              % (s['status'], s['steps'], s['driverWall_s'], 100 * err,
                 s['inletVelocity_m_s']), flush=True)

    tmp = tempfile.mkdtemp(prefix='.sensitivity-', dir=os.path.dirname(outDir))
    cols = list(rows[0].keys())
    with open(os.path.join(tmp, 'sensitivity.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        for r in rows:
            w.writerow({k: ('%.8g' % v) if isinstance(v, float) else v for k, v in r.items()})
    wall = time.time() - t0
    writeReport(tmp, rows, wall, a)
    plot(tmp, rows)
    publish(tmp, outDir)
    return verdict('Sensitivity', [r['error'] for r in rows], a.tolerance, wall, outDir)


def writeReport(d, rows, wall, a):
    L = ['# Sensitivity to domain size and grid ratio (seed Sec. 4, Fig. 3-4)\n',
         'Generated by `%s`; do not edit. Porosity 0.80 (on '
         'd_h = 0.85 d), d = 2 mm, i = 0.001, TRT (Lambda = %g), pressure inlet/outlet, '
         'periodic y. Wall time %.0f s.\n' % (commandLine('sensitivity/runSensitivity.py'), MAGIC, wall),
         'The seed reports all errors within 1 %. The force balance holds at steady state '
         'whatever the resolution; the inlet velocity is the quantity that converges with '
         'd/h (the last column: change against the finest grid).\n']
    for study in ('domain', 'grid'):
        R = [r for r in rows if r['study'] == study]
        if not R:
            continue
        L.append('## %s\n' % ('Domain size (h = %g mm)' % (R[0]['spacing_m'] * 1e3)
                              if study == 'domain' else 'Grid ratio (0.02 x 0.08 m)'))
        Uref = R[-1]['inlet_velocity_m_s']
        L.append('| H x L m | d/h | N | eps (lattice) | F/particle 1e-4 N/m | A dP/N | error % | '
                 'U 1e-4 m/s | U/U_finest - 1 | steps | wall s | state |')
        L.append('|---|---|---|---|---|---|---|---|---|---|---|---|')
        for r in R:
            L.append('| %g x %g | %g | %d | %.4f | %.5f | %.5f | %+.3f | %.4g | %s | %d | %.0f | %s |'
                     % (r['height_m'], r['length_m'], r['d_over_h'], r['N'],
                        r['porosity_lattice'], 1e4 * r['force_per_particle_N_per_m'],
                        1e4 * r['analytic_per_particle_N_per_m'], 100 * r['error'],
                        1e4 * r['inlet_velocity_m_s'],
                        ('%+.2f %%' % (100 * (r['inlet_velocity_m_s'] / Uref - 1)))
                        if study == 'grid' else '-', r['steps'], r['wall_s'], r['state']))
        L.append('')
    with open(os.path.join(d, 'report.md'), 'w') as f:
        f.write('\n'.join(L) + '\n')


def plot(d, rows):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    os.makedirs(os.path.join(d, 'plots'))
    for study, name, xlab in [('domain', 'fig03_domainSize', 'domain H x L [m]'),
                              ('grid', 'fig04_gridSize', 'grid ratio d/h')]:
        R = [r for r in rows if r['study'] == study]
        if not R:
            continue
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.8))
        x = list(range(len(R))) if study == 'domain' else [r['d_over_h'] for r in R]
        ax1.plot(x, [1e4 * r['force_per_particle_N_per_m'] for r in R], 'ko-', label='LBM (ours)')
        ax1.plot(x, [1e4 * r['analytic_per_particle_N_per_m'] for r in R], 'k--', label='A dP / N')
        ax1.set_ylabel('force per particle [1e-4 N/m]')
        ax1.set_title('(A) average hydrodynamic force')
        ax1.legend(fontsize=8)
        ax2.plot(x, [100 * r['error'] for r in R], 'ro-', label='force error vs A dP')
        if study == 'grid':
            Uref = R[-1]['inlet_velocity_m_s']
            ax2.plot(x, [100 * (r['inlet_velocity_m_s'] / Uref - 1) for r in R], 'bs-',
                     label='inlet velocity vs finest grid')
        ax2.axhline(0, color='grey', lw=0.8)
        ax2.set_ylabel('error [%]')
        ax2.set_title('(B) numerical error')
        ax2.legend(fontsize=8)
        for ax in (ax1, ax2):
            ax.set_xlabel(xlab)
            if study == 'domain':
                ax.set_xticks(x)
                ax.set_xticklabels(['%g x %g' % (r['height_m'], r['length_m']) for r in R])
        fig.tight_layout()
        fig.savefig(os.path.join(d, 'plots', name + '.png'), dpi=110)
        plt.close(fig)


if __name__ == '__main__':
    sys.exit(main())
