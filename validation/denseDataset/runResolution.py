#!/usr/bin/env python3
"""Resolution error of the dense data set, as data.

    runResolution.py [--spacings 2e-4,1e-4,5e-5] [--quick] [--out DIR]

A subset of the dense data set (porosity 0.5, 0.7, 0.9 on d_h = 0.85 d,
Re about 0.1, packing seed 1) rerun on successively halved lattices at the
relaxation time the solver chose on the data set's own 0.1 mm lattice
(diffusive scaling: steps and the steady-state check interval grow as
1/h^2).  Per point: the observed order p from the three levels and the
Richardson extrapolate of C_D Re with it; where the levels do not
converge monotonically with an order between 1 and 3 (the IMB's error
need not be asymptotic at d_h/h = 8.5, validation/squareArray), no
extrapolation: the finest value stands, and the change between the two
finest levels is the error estimate.  Then the dense data set's fit
(results/dense.csv, which must come from the same solver settings: rerun
runDense.py first) repeated with its drag corrected by the error of the
0.1 mm value, interpolated in porosity and taken as the same at every Re
(measured at Re ~ 0.1 only): the shift of the fitted exponents is the
discretisation uncertainty beside dragFit's intervals.

Writes DIR/resolution.csv and DIR/report.md (all-or-nothing).
--quick: porosity 0.7 only, 0.2 and 0.1 mm (checks the script).
"""
import argparse
import csv
import math
import os
import shutil
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'common'))
from lbmRuns import (ROOT, HEIGHT, RHO, MU, G, LENGTH, HYDRO, caseDict, runCase,  # noqa: E402
                     stateText, demPack, tool, fitDrag, publish, commandLine)
from runDense import D, gradientFor, fitValue   # noqa: E402

PROG = 'runResolution'
POROSITIES = [0.5, 0.7, 0.9]
RE = 0.1
BASE_STEPS = 150000     # runDense.py's step limit at 0.1 mm


def runLevel(lbm, packing, N, eps0, spacing, tau, runs, resume):
    key = 'eps%.2f_h%gmm' % (eps0, spacing * 1e3)
    i = gradientFor(RE, eps0, N)
    steps = int(BASE_STEPS * (1e-4 / spacing) ** 2)
    runDir = os.path.join(runs, key)
    case = caseDict(i, packing, spacing, os.path.join(runDir, 'out'), steps, tau=tau)
    # The steady check over the same physical time at every level
    case['run']['checkInterval'] = max(1, round(case['run']['checkInterval']
                                                * (1e-4 / spacing) ** 2))
    s = runCase(lbm, case, runDir, key, PROG, resume)
    u = s['inletVelocity_m_s'] / s['porosity']
    Re = RHO * u * D / MU
    CdRe = s['dragForce_N_per_m'] / N / (0.5 * RHO * u * u * D) * Re
    return {'key': key, 'eps_target': eps0, 'spacing': spacing, 'dh_over_h': HYDRO * D / spacing,
            'tau': s['lattice']['tau'] if 'lattice' in s else tau, 'eps': s['porosity'], 'Re': Re,
            'CdRe': CdRe, 'steps': s['steps'], 'wall': s['driverWall_s'], 'state': stateText(s),
            'summary': s}


def richardson(f, r):
    """Observed order and estimate of the converged value from values on
    h, h/r, h/r^2 (coarse first): the Richardson extrapolate when the
    levels converge monotonically at an order in (1, 3), otherwise the
    finest value (see the header); also whether it was extrapolated."""
    p = float('nan')
    if len(f) >= 3 and (f[-3] - f[-2]) * (f[-2] - f[-1]) > 0:
        p = math.log(abs(f[-3] - f[-2]) / abs(f[-2] - f[-1])) / math.log(r)
    if 1.0 < p < 3.0:
        return p, f[-1] + (f[-1] - f[-2]) / (r ** p - 1.0), True
    return p, f[-1], False


def correctedFit(dragFit, correction, runs):
    """The dense data set's fit with its drag divided by (1 + error(eps))."""
    dense = os.path.join(HERE, 'results', 'dense.csv')
    if not os.path.exists(dense):
        return None
    states, drag, raw = [], {}, {}
    with open(dense) as f:
        for row in csv.DictReader(f):
            st = {'key': row['key'], 'eps': float(row['porosity']), 'd': D,
                  'U': float(row['velocity_m_s']), 'N': int(row['N'])}
            raw[st['key']] = float(row['lbm_drag_N_per_m'])
            drag[st['key']] = raw[st['key']] / (1.0 + correction(st['eps']))
            states.append(st)
    return fitDrag(dragFit, states, raw, runs, PROG)[0], fitDrag(dragFit, states, drag, runs, PROG)[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--spacings', default=None, help='coarse to fine [m] (default 2e-4,1e-4,5e-5)')
    ap.add_argument('--quick', action='store_true')
    ap.add_argument('--out', default=None)
    ap.add_argument('--resume', action='store_true',
                    help='reuse finished runs of identical cases in OUT-runs/')
    ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'bin'))
    a = ap.parse_args()
    spacings = [float(x) for x in (a.spacings or ('2e-4,1e-4' if a.quick
                                                   else '2e-4,1e-4,5e-5')).split(',')]
    outDir = os.path.abspath(a.out or os.path.join(
        HERE, 'results-resolution-quick' if a.quick else 'results-resolution'))
    lbm, pack, dragFit = (tool(a.bin, n, PROG) for n in ('lbmImb2D', 'demPack', 'dragFit'))
    runs = outDir + '-runs'
    if os.path.exists(runs) and not a.resume:
        shutil.rmtree(runs)
    os.makedirs(runs, exist_ok=True)
    t0 = time.time()
    rows, points = [], []
    for eps0 in ([0.7] if a.quick else POROSITIES):
        packing = os.path.join(runs, 'packing_eps%.2f_s1.csv' % eps0)
        demPack(pack, packing, PROG, porosity=eps0, d=D, seed=1)
        with open(packing) as f:
            N = sum(1 for _ in f) - 1
        # tau of the data set's own lattice (the solver's rule at 0.1 mm)
        ref = runLevel(lbm, packing, N, eps0, 1e-4, None, runs, a.resume)
        tau = ref['summary']['lattice']['tau']
        level = []
        for h in spacings:
            r = ref if h == 1e-4 else runLevel(lbm, packing, N, eps0, h, tau, runs, a.resume)
            print('eps %.2f, h = %g mm (d_h/h = %.1f, tau %.4f): C_D Re = %.5g, %s, %.0f s'
                  % (eps0, h * 1e3, r['dh_over_h'], tau, r['CdRe'], r['state'], r['wall']),
                  flush=True)
            level.append(r)
        rows += level
        p, fInf, extrapolated = richardson([r['CdRe'] for r in level],
                                           spacings[0] / spacings[1])
        at01 = [r for r in level if r['spacing'] == 1e-4]
        points.append({'eps': level[-1]['eps'], 'eps_target': eps0, 'order': p, 'CdReInf': fInf,
                       'extrapolated': extrapolated,
                       'err01': at01[0]['CdRe'] / fInf - 1 if at01 else float('nan'),
                       'errFinest': (level[-1]['CdRe'] / fInf - 1 if extrapolated else
                                     level[-1]['CdRe'] / level[-2]['CdRe'] - 1)})

    def correction(eps):
        pts = sorted((q['eps'], q['err01']) for q in points if not math.isnan(q['err01']))
        if not pts:
            return 0.0
        if eps <= pts[0][0]:
            return pts[0][1]
        for (e0, v0), (e1, v1) in zip(pts, pts[1:]):
            if eps <= e1:
                return v0 + (v1 - v0) * (eps - e0) / (e1 - e0)
        return pts[-1][1]

    fits = None if a.quick else correctedFit(dragFit, correction, runs)
    tmp = tempfile.mkdtemp(prefix='.resolution-', dir=os.path.dirname(outDir))
    with open(os.path.join(tmp, 'resolution.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['eps_target', 'porosity', 'spacing_mm', 'dh_over_h', 'tau', 'Re', 'CdRe',
                    'steps', 'wall_s', 'state'])
        for r in rows:
            w.writerow([r['eps_target'], '%.6g' % r['eps'], '%g' % (r['spacing'] * 1e3),
                        '%.4g' % r['dh_over_h'], '%.6g' % r['tau'], '%.5g' % r['Re'],
                        '%.8g' % r['CdRe'], r['steps'], '%.1f' % r['wall'], r['state']])
    writeReport(tmp, rows, points, fits, time.time() - t0)
    publish(tmp, outDir)
    print('Results: ' + outDir)
    return 0


def writeReport(d, rows, points, fits, wall):
    L = ['# Resolution error of the dense data set\n',
         'Generated by `%s`; do not edit. Porosity targets %s, Re about %g, packing seed 1, '
         'd = 2 mm, 0.02 x 0.08 m as the data set; every level at the tau the solver chose '
         'at 0.1 mm (diffusive scaling). Wall time %.0f s.\n'
         % (commandLine('denseDataset/runResolution.py'),
            ', '.join('%.2f' % q['eps_target'] for q in points), RE, wall),
         '| eps | h mm | d_h/h | tau | Re | C_D Re | steps | wall s | state |',
         '|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        L.append('| %.4f | %g | %.1f | %.4f | %.3g | %.5g | %d | %.0f | %s |'
                 % (r['eps'], r['spacing'] * 1e3, r['dh_over_h'], r['tau'], r['Re'], r['CdRe'],
                    r['steps'], r['wall'], r['state']))
    L += ['\n## Richardson extrapolation\n',
          '| eps | observed order | C_D Re converged (estimate) | error at 0.1 mm (d_h/h = 17) | '
          'error on the finest level |', '|---|---|---|---|---|']
    for q in points:
        L.append('| %.4f | %.2f | %.5g%s | %+.2f %% | %+.2f %%%s |'
                 % (q['eps'], q['order'], q['CdReInf'],
                    '' if q['extrapolated'] else ' (finest level: not asymptotic)',
                    100 * q['err01'], 100 * q['errFinest'],
                    '' if q['extrapolated'] else ' (change from the level before)'))
    if fits:
        raw, cor = fits
        b0, b0lo, b0hi = fitValue(raw, 'c fixed', 'b')
        b1 = fitValue(cor, 'c fixed', 'b')[0]
        a0 = fitValue(raw, 'c fixed', 'a')[0]
        a1 = fitValue(cor, 'c fixed', 'a')[0]
        L += ['\n## Effect on the fit of the dense data set\n',
              'The data set\'s drag divided by (1 + error at 0.1 mm), the error interpolated '
              'linearly in porosity between the points above (constant outside), and refitted '
              'with c = -1: b = %.3f -> %.3f (discretisation shift %+.3f, against the 95 %% '
              'interval %.3f to %.3f of the fit); a = %.3g -> %.3g.\n'
              % (b0, b1, b1 - b0, b0lo, b0hi, a0, a1)]
    with open(os.path.join(d, 'report.md'), 'w') as f:
        f.write('\n'.join(L) + '\n')


if __name__ == '__main__':
    sys.exit(main())
