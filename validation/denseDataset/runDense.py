#!/usr/bin/env python3
"""Beyond the seed: a denser resolved data set and the drag-law fit on it.

    runDense.py [--spacing 1e-4] [--quick] [--out DIR]

Porosity 0.50 to 0.95 in steps of 0.05 (on d_h = 0.85 d), d = 2 mm, three
Reynolds numbers, three random packings per point (demPack seeds 1-3) for
error bars; 0.02 x 0.08 m, pressure inlet/outlet, periodic y, as Table 1.
The hydraulic gradient for a target Re (interstitial, Re = rho u d / mu) is
estimated for the first (lowest) Re from the seed's proposed law and the
force balance, for the others from the Re per unit gradient measured in the
first run of the same packing; the Re actually reached is measured and used.  Then every law on our velocities, dragFit
(c free and c = -1) on all points, and the questions the issue asks:
do the seed's exponents hold, and how does Di Felice as published compare
with the seed's evaluation of it.

Writes DIR/dense.csv, fit.txt, powerLawCoeffs, report.md, plots/ (all-or-nothing).
--quick: porosities 0.6 and 0.8, Re 0.1 and 1, one packing, 0.2 mm (checks the script).
"""
import argparse
import csv
import math
import os
import re
import shutil
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'common'))
from lbmRuns import (ROOT, LENGTH, HEIGHT, RHO, MU, G, HYDRO, LAWS, caseDict,  # noqa: E402
                     runCase, stateText, demPack, tool, evaluateLaws, fitDrag, fittedPowerLaw, median,
                     publish, verdict, commandLine)

PROG = 'runDense'
D = 0.002
POROSITIES = [0.50 + 0.05 * k for k in range(10)]
REYNOLDS = [0.1, 1.0, 10.0]
SEEDS = [1, 2, 3]
SEED_A, SEED_B = 28.2087, -7.25       # seed Eq. 23 (c = -1)


def gradientFor(Re, eps, N):
    """Hydraulic gradient giving interstitial Re by the seed's law: drag per disk
    F = 1/2 rho u^2 d a eps^b / Re = (a/2) mu u eps^b, and A dP = N F + N A_p dP/L."""
    u = Re * MU / (RHO * D)
    F = 0.5 * SEED_A * MU * u * eps ** SEED_B
    Ap = math.pi * (HYDRO * D) ** 2 / 4
    # H dP = N F + N Ap dP / L  ->  dP = N F / (H - N Ap / L)
    dP = N * F / (HEIGHT - N * Ap / LENGTH)
    return dP / (RHO * G * LENGTH)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--spacing', type=float, default=None, help='lattice spacing [m] (default 1e-4)')
    ap.add_argument('--quick', action='store_true')
    ap.add_argument('--max-steps', type=int, default=150000)
    ap.add_argument('--tolerance', type=float, default=0.01)
    ap.add_argument('--out', default=None)
    ap.add_argument('--resume', action='store_true',
                    help='reuse finished runs of identical cases in OUT-runs/')
    ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'bin'))
    a = ap.parse_args()
    spacing = a.spacing or (2e-4 if a.quick else 1e-4)
    outDir = os.path.abspath(a.out or os.path.join(HERE, 'results-quick' if a.quick else 'results'))
    lbm, pack = tool(a.bin, 'lbmImb2D', PROG), tool(a.bin, 'demPack', PROG)
    dragCalc, dragFit = tool(a.bin, 'dragCalc', PROG), tool(a.bin, 'dragFit', PROG)
    runs = outDir + '-runs'
    if os.path.exists(runs) and not a.resume:
        shutil.rmtree(runs)
    os.makedirs(runs, exist_ok=True)
    porosities = [0.6, 0.8] if a.quick else POROSITIES
    reynolds = [0.1, 1.0] if a.quick else REYNOLDS
    seeds = [1] if a.quick else SEEDS

    t0 = time.time()
    states = []
    total = len(porosities) * len(reynolds) * len(seeds)
    for eps0 in porosities:
        for seed in seeds:
            packing = os.path.join(runs, 'packing_eps%.2f_s%d.csv' % (eps0, seed))
            demPack(pack, packing, PROG, porosity=eps0, d=D, seed=seed)
            with open(packing) as f:
                N = sum(1 for _ in f) - 1
            ReOverI = None   # measured Re per unit gradient of this packing
            for Re in reynolds:
                # the first run from the seed's law, repeated once from its
                # measured permeability if it missed the target by > 30 %;
                # the next ones from that permeability (exact in Stokes flow)
                i = gradientFor(Re, eps0, N) if ReOverI is None else Re / ReOverI
                key = 'eps%.2f_Re%g_s%d' % (eps0, Re, seed)
                print('[%d/%d] %s: N = %d, i = %.4g' % (len(states) + 1, total, key, N, i),
                      flush=True)
                runDir = os.path.join(runs, key)
                for attempt in range(2):
                    s = runCase(lbm, caseDict(i, packing, spacing, os.path.join(runDir, 'out'),
                                              a.max_steps), runDir, key, PROG, a.resume)
                    u = s['inletVelocity_m_s'] / s['porosity']
                    reached = RHO * u * D / MU
                    if ReOverI is not None or abs(reached / Re - 1) <= 0.3:
                        break
                    ReOverI = reached / i
                    i = Re / ReOverI
                    print('    Re = %.3g: again with i = %.4g' % (reached, i), flush=True)
                AdP = HEIGHT * RHO * G * i * LENGTH
                st = {'key': key, 'eps_target': eps0, 'Re_target': Re, 'seed': seed, 'N': N,
                      'd': D, 'd_h': HYDRO * D, 'eps': s['porosity'], 'U': s['inletVelocity_m_s'],
                      'gradient': i, 'AdP': AdP, 'summary': s,
                      'error': s['totalForce_N_per_m'] / AdP - 1}
                u = st['U'] / st['eps']
                st['Re'] = RHO * u * D / MU
                if Re == reynolds[0]:   # the permeability from the run that hit its target
                    ReOverI = st['Re'] / i
                st['Cd'] = s['dragForce_N_per_m'] / N / (0.5 * RHO * u * u * D)
                states.append(st)
                print('    %s after %d steps (%.0f s): Re = %.3g, error %+.3f %%'
                      % (s['status'], s['steps'], s['driverWall_s'], st['Re'], 100 * st['error']),
                      flush=True)

    lbmDrag = {st['key']: st['summary']['dragForce_N_per_m'] for st in states}
    drag = evaluateLaws(dragCalc, states, runs, PROG)
    fitText, coeffs = fitDrag(dragFit, states, lbmDrag, runs, PROG)
    fitted, _ = fittedPowerLaw(coeffs)
    drag.update(evaluateLaws(dragCalc, states, runs, PROG, [fitted]))
    laws = LAWS + [fitted]
    seedCheck = compareSeedExponents(dragFit, runs, states, lbmDrag)

    tmp = tempfile.mkdtemp(prefix='.dense-', dir=os.path.dirname(outDir))
    cols = ['key', 'eps_target', 'Re_target', 'seed', 'N', 'porosity', 'gradient',
            'velocity_m_s', 'Re', 'Cd', 'CdRe', 'AdP_N_per_m', 'lbm_total_N_per_m',
            'lbm_drag_N_per_m', 'error'] + ['%s_over_lbm' % n for n, *_ in laws] + \
        ['steps', 'wall_s', 'state']
    with open(os.path.join(tmp, 'dense.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(cols)
        for st in states:
            s = st['summary']
            vals = [st['key'], st['eps_target'], st['Re_target'], st['seed'], st['N'], st['eps'],
                    st['gradient'], st['U'], st['Re'], st['Cd'], st['Cd'] * st['Re'], st['AdP'],
                    s['totalForce_N_per_m'], lbmDrag[st['key']], st['error']]
            vals += [drag[n][st['key']] / lbmDrag[st['key']] for n, *_ in laws]
            vals += [s['steps'], s['driverWall_s'], stateText(s)]
            w.writerow([('%.8g' % v) if isinstance(v, float) else v for v in vals])
    with open(os.path.join(tmp, 'fit.txt'), 'w') as f:
        f.write(fitText)
    shutil.copy(coeffs, os.path.join(tmp, 'powerLawCoeffs'))
    wall = time.time() - t0
    writeReport(tmp, states, drag, laws, lbmDrag, fitText, seedCheck, spacing, wall, a)
    plot(tmp, states, drag, lbmDrag, fitText)
    publish(tmp, outDir)
    return verdict('Dense data set', [st['error'] for st in states], a.tolerance, wall, outDir)


def compareSeedExponents(dragFit, runs, states, lbmDrag):
    """dragFit's c-fixed fit, and the rms misfit of the seed's own Eq. 23 on our data."""
    res = []
    for st in states:
        pred = SEED_A * st['eps'] ** SEED_B / st['Re']
        res.append(math.log(st['Cd'] / pred))
    rms = math.sqrt(sum(r * r for r in res) / len(res))
    bias = sum(res) / len(res)
    return {'rms_lnCd': rms, 'mean_lnCd': bias}


def writeReport(d, states, drag, laws, lbmDrag, fitText, seedCheck, spacing, wall, a):
    L = ['# Dense resolved data set and drag-law fit (beyond the seed)\n',
         'Generated by `%s`; do not edit. d = 2 mm, 0.02 x 0.08 m, '
         'lattice spacing %g mm (d/h = %g), TRT, pressure inlet/outlet, periodic y; porosity on '
         'd_h = 0.85 d. %d runs, wall time %.0f s (%.1f min)%s.\n'
         % (commandLine('denseDataset/runDense.py'), spacing * 1e3, D / spacing, len(states), wall,
            wall / 60, '' if not a.resume else ' (resumed: the runs\' own solver times add up '
            'to %.0f s)' % sum(st['summary']['driverWall_s'] for st in states)),
         'Worst force balance |F/(A dP) - 1| = %.3f %%.\n' % (100 * max(abs(s['error']) for s in states)),
         '## Fit of C_D = a eps^b Re^c to these data (`dragFit`)\n',
         '```\n' + fitText.strip() + '\n```\n',
         '## Do the seed\'s exponents hold?\n',
         'Seed Eq. 23 (a = 28.2087, b = -7.25, c = -1) on our data: mean of ln(C_D,LBM / C_D,Eq.23) '
         '= %+.3f (a factor %.3g), rms %.3f. Compare the fitted b and c above (with their 95 %% '
         'intervals) with -7.25 and -1.\n' % (seedCheck['mean_lnCd'], math.exp(seedCheck['mean_lnCd']),
                                           seedCheck['rms_lnCd']),
         exponentStatement(fitText) + '\n',
         diFeliceStatement(drag, lbmDrag, states) + '\n',
         '## Laws against our LBM drag (law / LBM)\n',
         '| law | median | min | max |', '|---|---|---|---|']
    for n, *_ in laws:
        r = [drag[n][st['key']] / lbmDrag[st['key']] for st in states]
        L.append('| %s | %.3g | %.3g | %.3g |' % (n, median(r), min(r), max(r)))
    L.append('\n`DiFelice` is Di Felice (1994) with the square root in C_D; '
             '`DiFelice_paperEvaluation` the seed\'s evaluation (no square root, the sphere force '
             'taken as the force per metre on a disk).\n')
    L.append('## Per point (mean and spread over the packings)\n')
    L.append('| eps | Re target | Re (mean) | C_D Re mean | C_D Re min-max | error % worst | state |')
    L.append('|---|---|---|---|---|---|---|')
    groups = {}
    for st in states:
        groups.setdefault((st['eps_target'], st['Re_target']), []).append(st)
    for (e, R), G_ in sorted(groups.items()):
        cr = [s['Cd'] * s['Re'] for s in G_]
        L.append('| %.2f | %g | %.3g | %.4g | %.4g-%.4g | %+.3f | %s |'
                 % (e, R, sum(s['Re'] for s in G_) / len(G_), sum(cr) / len(cr), min(cr), max(cr),
                    100 * max((s['error'] for s in G_), key=abs),
                    ', '.join(sorted({s['summary']['status'] for s in G_}))))
    with open(os.path.join(d, 'report.md'), 'w') as f:
        f.write('\n'.join(L) + '\n')


def fitValue(fitText, block, name):
    """(value, lo, hi) of coefficient `name` in dragFit's `block` ('c free' or
    'c fixed') printout."""
    part = fitText.split(block, 1)[1]
    m = re.search(r'^\s*%s = (\S+)\s+95%% CI \[(\S+), (\S+)\]' % name, part, re.M)
    return tuple(float(x) for x in m.groups())


def exponentStatement(fitText):
    b, blo, bhi = fitValue(fitText, 'c fixed', 'b')
    c, clo, chi = fitValue(fitText, 'c free', 'c')
    a, alo, ahi = fitValue(fitText, 'c fixed', 'a')
    inside = lambda v, lo, hi: 'inside' if lo <= v <= hi else 'outside'   # noqa: E731
    return ('**Answer.** With c = -1, b = %.3g (95 %% CI %.3g to %.3g): the seed\'s b = -7.25 is '
            '%s it, so its porosity exponent %s on these packings. With c free, '
            'c = %.3g (CI %.3g to %.3g): c = -1 is %s it. The prefactor with c = -1, a = %.3g '
            '(CI %.3g to %.3g), has the seed\'s 28.2087 %s it.'
            % (b, blo, bhi, inside(-7.25, blo, bhi),
               'holds' if blo <= -7.25 <= bhi else 'does not hold', c, clo, chi,
               inside(-1, clo, chi),
               a, alo, ahi, inside(28.2087, alo, ahi)))


def diFeliceStatement(drag, lbmDrag, states):
    r = [drag['DiFelice'][st['key']] / lbmDrag[st['key']] for st in states]
    q = [drag['DiFelice_paperEvaluation'][st['key']] / lbmDrag[st['key']] for st in states]
    return ('**Di Felice.** As published (C_D with the square root, on disks per unit solid '
            'volume) it gives a median %.3g of our LBM drag (%.3g to %.3g); the seed\'s '
            'evaluation of it gives a median %.2g (%.2g to %.2g), i.e. %.0f times less drag '
            'than the correct formula%s.'
            % (median(r), min(r), max(r), median(q), min(q), max(q), median(r) / median(q),
               ': the seed\'s under-prediction of drag by Di Felice is mostly that evaluation, '
               'not the law' if median(r) / median(q) > 10 else ''))


def plot(d, states, drag, lbmDrag, fitText):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    os.makedirs(os.path.join(d, 'plots'))
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for R, c in zip(REYNOLDS, ['tab:blue', 'tab:orange', 'tab:green']):
        pts = {}
        for st in states:
            if st['Re_target'] == R:
                pts.setdefault(st['eps_target'], []).append(st)
        if not pts:
            continue
        e = sorted(pts)
        m = [sum(s['Cd'] * s['Re'] for s in pts[k]) / len(pts[k]) for k in e]
        lo = [m[j] - min(s['Cd'] * s['Re'] for s in pts[k]) for j, k in enumerate(e)]
        hi = [max(s['Cd'] * s['Re'] for s in pts[k]) - m[j] for j, k in enumerate(e)]
        ax.errorbar([sum(s['eps'] for s in pts[k]) / len(pts[k]) for k in e], m, yerr=[lo, hi],
                    fmt='o', color=c, capsize=3, label='LBM, Re target %g' % R)
    e = [0.48 + 0.005 * k for k in range(96)]
    ax.plot(e, [SEED_A * x ** SEED_B for x in e], 'k--', label='seed Eq. 23: C_D Re = 28.2 eps^-7.25')
    a_, b_ = fitValue(fitText, 'c fixed', 'a')[0], fitValue(fitText, 'c fixed', 'b')[0]
    ax.plot(e, [a_ * x ** b_ for x in e], 'k-', label='fit, c = -1: C_D Re = %.3g eps^%.3g' % (a_, b_))
    finish(plt, fig, ax, d, 'CdRe_vs_porosity', 'C_D Re = 2 F / (mu u)')

    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for n, mk in [('DiFelice', 's'), ('DiFelice_paperEvaluation', 'v'), ('Gidaspow', '^'),
                  ('Beetstra', 'x'), ('proposed2D', 'D')]:
        ax.plot([st['eps'] for st in states], [drag[n][st['key']] / lbmDrag[st['key']] for st in states],
                mk, label=n, alpha=0.7)
    ax.axhline(1.0, color='grey', lw=0.8)
    finish(plt, fig, ax, d, 'lawsOverLbm', 'law drag / LBM drag')


def finish(plt, fig, ax, d, name, ylabel):
    ax.set_yscale('log')
    ax.set_xlabel('porosity eps (on d_h)')
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(d, 'plots', name + '.png'), dpi=110)
    plt.close(fig)


if __name__ == '__main__':
    sys.exit(main())
