#!/usr/bin/env python3
"""Runs the seed paper's Table 1 with this project's tools and compares.

    runTable1.py [--quick] [--samples 1,6,11] [--spacing 1e-4] [--out DIR]

For every sample: the packing from demPack (--seed-table1: the seed's particle
counts, d_h = 0.85 d, periodic in y), the resolved flow from lbmImb2D at the
seed's resolution (0.1 mm, 800 x 200) to steady state, then every drag law of
the library evaluated by dragCalc on *our* porosity and inlet velocity.

Writes into DIR (default: results/, or results-quick/ with --quick):
    results.csv        one row per sample (units in the column names)
    segments.csv       mean force per particle in 14 segments along x (Fig. 10)
    timeSeries/NN.csv  inlet velocity and total force against time (Fig. 6-7)
    fit.txt            dragFit on our LBM drag (c free and c = -1)
    powerLawCoeffs     the c = -1 fit as a dictionary for the drag library
    report.md          the table, the checks, the fit, wall times
    plots/*.png        the seed's Figures 6-18 from these data (plotTable1.py)
Per-sample working folders (cases, logs, full outputs) go to DIR-runs/.

Exit status: 0 when every sample's total force is within the tolerance
(--tolerance, default 0.5 %) of the exact momentum balance (pressure plus
the net momentum flux through the ends; A dP, the seed's check, is
reported beside it); 3 when the results
were written but a sample missed that check; 1 when a tool failed (nothing
written); 2 on usage errors.  Results are written all-or-nothing (a temporary folder that
replaces DIR at the end), so a failed run never leaves tables that look
complete.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'common'))
from lbmRuns import (ROOT, MAGIC, LENGTH, HEIGHT, RHO, NU, G, HYDRO, LAWS,  # noqa: E402
                     AVERAGE_FRACTION, caseDict, runCase, stateText, evaluateLaws,
                     fitDrag, fittedPowerLaw, median, commandLine, momentumBalance,
                     BALANCE_COLUMN, publish, verdict, tool as findTool,
                     fail as failWith)

PROG = 'runTable1'
TABLE1 = os.path.join(ROOT, 'validation', 'seedTable1', 'table1.csv')
COUNTS = {(0.002, '0.53'): 332, (0.002, '0.70'): 215, (0.002, '0.80'): 144,
          (0.002, '0.90'): 70, (0.001, '0.80'): 570, (0.003, '0.80'): 63,
          (0.004, '0.80'): 35}
SEGMENTS = 14                        # Fig. 10
QUICK_SAMPLES = [6, 11, 15, 18]
QUICK_SPACING = 2e-4


def fail(msg, code=1):
    failWith(PROG, msg, code)


def tool(binDir, name):
    return findTool(binDir, name, PROG)


def readTable1():
    with open(TABLE1, newline='') as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r['sample'] = int(r['sample'])
        r['d'] = float(r['d_p_m'])
        r['gradient'] = float(r['gradient'])
        r['N'] = COUNTS[(r['d'], r['porosity'])]
    return rows


def packingFile(packDir, d, N):
    return os.path.join(packDir, 'table1_d%dmm_N%d.csv' % (round(d * 1000), N))


def segmentForces(runDir, N):
    """Mean x-force per particle for particles centred in each of 14 segments."""
    sums, counts = [0.0] * SEGMENTS, [0] * SEGMENTS
    with open(os.path.join(runDir, 'out', 'particleForces.csv'), newline='') as f:
        for r in csv.DictReader(f):
            k = min(SEGMENTS - 1, int(float(r['x_m']) / LENGTH * SEGMENTS))
            sums[k] += float(r['fx_N_per_m'])
            counts[k] += 1
    if sum(counts) != N:
        fail('%s: %d particle forces, expected %d' % (runDir, sum(counts), N))
    return [s / c if c else float('nan') for s, c in zip(sums, counts)], counts


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--quick', action='store_true',
                    help='samples %s on a %.1f mm lattice (CI check of the pipeline)'
                    % (QUICK_SAMPLES, QUICK_SPACING * 1e3))
    ap.add_argument('--samples', help='comma-separated sample numbers (default all 30)')
    ap.add_argument('--spacing', type=float, help='lattice spacing [m] (default 1e-4)')
    ap.add_argument('--tolerance', type=float, default=0.005,
                    help='allowed |F_LBM/(exact momentum balance) - 1| (default 0.005)')
    ap.add_argument('--max-steps', type=int, default=40000,
                    help='steps after which a run that has not met the steady criterion '
                    '(unsteady wakes) is time-averaged over its last %d %%%% (default 40000)'
                    % (100 * AVERAGE_FRACTION))
    ap.add_argument('--out', help='output folder')
    ap.add_argument('--lbm-hydro-factor', type=float, default=HYDRO,
                    help='d_h/d of the solid disks in the LBM (default %g, the seed\'s '
                    'convention; 1 = solid disks of the full diameter, an experiment on '
                    'what the seed\'s velocities imply)' % HYDRO)
    ap.add_argument('--resume', action='store_true',
                    help='reuse finished runs of identical cases in the working folder '
                    '(an interrupted run continues; laws and reports are redone)')
    ap.add_argument('--no-plots', action='store_true', help='skip the PNG figures')
    ap.add_argument('--work', help='working folder of the runs (default: OUT-runs)')
    ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'bin'))
    a = ap.parse_args()

    spacing = a.spacing or (QUICK_SPACING if a.quick else 1e-4)
    if not (0 < a.lbm_hydro_factor <= 1):
        fail('--lbm-hydro-factor %g: must be in (0, 1]' % a.lbm_hydro_factor, 2)
    if not (0 < spacing <= 5e-4):
        fail('--spacing %g: must be in (0, 5e-4] m' % spacing, 2)
    rows = readTable1()
    if a.samples:
        try:
            wanted = [int(s) for s in a.samples.split(',')]
        except ValueError:
            fail('--samples %s: comma-separated integers 1-30' % a.samples, 2)
    else:
        wanted = QUICK_SAMPLES if a.quick else [r['sample'] for r in rows]
    bad = [s for s in wanted if s not in {r['sample'] for r in rows}]
    if bad:
        fail('--samples: no sample %s in %s (valid: 1-30)' % (bad, TABLE1), 2)
    rows = [r for r in rows if r['sample'] in wanted]
    outDir = os.path.abspath(a.out or os.path.join(HERE, 'results-quick' if a.quick else 'results'))

    demPack, lbm = tool(a.bin, 'demPack'), tool(a.bin, 'lbmImb2D')
    dragCalc, dragFit = tool(a.bin, 'dragCalc'), tool(a.bin, 'dragFit')

    parent = os.path.dirname(outDir)
    os.makedirs(parent, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix='.table1-', dir=parent)
    runs = os.path.abspath(a.work or outDir + '-runs')
    if os.path.exists(runs) and not a.resume:
        shutil.rmtree(runs)
    os.makedirs(os.path.join(tmp, 'timeSeries'))
    packDir = os.path.join(runs, 'packings')
    t0 = time.time()
    r = subprocess.run([demPack, '--seed-table1', packDir], capture_output=True, text=True)
    if r.returncode != 0:
        fail('demPack failed: ' + r.stderr.strip())
    packTime = time.time() - t0

    states, segments = [], {}
    for k, row in enumerate(rows):
        print('[%d/%d] sample %d: porosity %s, d = %g mm, i = %g, N = %d'
              % (k + 1, len(rows), row['sample'], row['porosity'], row['d'] * 1e3,
                 row['gradient'], row['N']), flush=True)
        runDir = os.path.join(runs, 'sample%02d' % row['sample'])
        case = caseDict(row['gradient'], packingFile(packDir, row['d'], row['N']), spacing,
                        os.path.join(runDir, 'out'), a.max_steps, hydro=a.lbm_hydro_factor)
        s = runCase(lbm, case, runDir, 'sample %d' % row['sample'], PROG, a.resume)
        if s['nParticles'] != row['N']:
            fail('sample %d: %d particles in the packing, expected %d'
                 % (row['sample'], s['nParticles'], row['N']))
        dP = RHO * G * row['gradient'] * LENGTH
        st = {
            'key': row['sample'], 'sample': row['sample'], 'row': row, 'N': row['N'], 'd': row['d'],
            'd_h': a.lbm_hydro_factor * row['d'], 'eps': s['porosity'], 'U': s['inletVelocity_m_s'],
            'dP': dP, 'AdP': HEIGHT * dP, 'summary': s,
        }
        st['analyticDrag'] = st['AdP'] - s['pressureForce_N_per_m']
        st['error'] = s['totalForce_N_per_m'] / st['AdP'] - 1
        st['balance'] = momentumBalance(lbm, case, runDir, s, PROG)
        states.append(st)
        segments[row['sample']] = segmentForces(runDir, row['N'])
        shutil.copy(os.path.join(runDir, 'out', 'timeSeries.csv'),
                    os.path.join(tmp, 'timeSeries', '%02d.csv' % row['sample']))
        b = st['balance']
        print('    %s after %d steps (%.0f s): U = %.4g m/s, F = %.5g N/m, '
              'A dP = %.5g N/m, error %+.3f %%; net momentum outflow %.3f %% of A dP, '
              'F / exact balance - 1 = %+.4f %%'
              % (s['status'], s['steps'], s['driverWall_s'], st['U'],
                 s['totalForce_N_per_m'], st['AdP'], 100 * st['error'],
                 -100 * b['netMomentumIn_N_per_m'] / st['AdP'],
                 100 * (b['forceOverBalance'] - 1)), flush=True)

    lbmDrag = {st['sample']: st['summary']['dragForce_N_per_m'] for st in states}
    drag = evaluateLaws(dragCalc, states, runs, PROG)
    fitText, coeffs = (None, None)
    laws = list(LAWS)
    if len(states) >= 4:
        fitText, coeffs = fitDrag(dragFit, states, lbmDrag, runs, PROG)
        shutil.copy(coeffs, os.path.join(tmp, 'powerLawCoeffs'))
        with open(os.path.join(tmp, 'fit.txt'), 'w') as f:
            f.write(fitText)
        # close the loop: the fitted law, as the powerLaw model reads it
        fitted, _ = fittedPowerLaw(coeffs)
        drag.update(evaluateLaws(dragCalc, states, runs, PROG, [fitted]))
        laws.append(fitted)

    # results.csv
    cols = ['sample', 'porosity_label', 'porosity', 'N', 'd_m', 'gradient',
            'velocity_m_s', 'paper_velocity_m_s', 'Re_interstitial',
            'analytic_total_N_per_m', 'analytic_drag_N_per_m',
            'lbm_total_N_per_m', 'lbm_drag_N_per_m', 'lbm_total_error',
            'net_momentum_outflow_N_per_m', 'exact_balance_N_per_m', 'lbm_over_exact_balance',
            'paper_lbm_total_N_per_m', 'paper_lbm_drag_N_per_m',
            'paper_gidaspow_total_N_per_m', 'paper_gidaspow_drag_N_per_m',
            'paper_difelice_total_N_per_m', 'paper_difelice_drag_N_per_m']
    cols += ['%s_drag_N_per_m' % n for n, *_ in laws]
    cols += ['%s_over_lbm' % n for n, *_ in laws]
    cols += ['steps', 'dt_s', 'tau', 'physical_time_s', 'wall_s', 'status']
    with open(os.path.join(tmp, 'results.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(cols)
        for st in states:
            s, row, n = st['summary'], st['row'], st['sample']
            vals = [n, row['porosity'], s['porosity'], st['N'], st['d'], row['gradient'],
                    st['U'], float(row['velocity_1e-4_m_s']) * 1e-4,
                    st['U'] / st['eps'] * st['d'] / NU,
                    st['AdP'], st['analyticDrag'],
                    s['totalForce_N_per_m'], lbmDrag[n], st['error'],
                    -st['balance']['netMomentumIn_N_per_m'], st['balance']['balance_N_per_m'],
                    st['balance']['forceOverBalance'],
                    float(row['lbm_total_1e-2N']) * 1e-2, float(row['lbm_drag_1e-2N']) * 1e-2,
                    float(row['gidaspow_total_1e-2N']) * 1e-2,
                    float(row['gidaspow_drag_1e-2N']) * 1e-2,
                    float(row['difelice_total_1e-2N']) * 1e-2,
                    float(row['difelice_drag_1e-5N']) * 1e-5]
            vals += [drag[name][n] for name, *_ in laws]
            vals += [drag[name][n] / lbmDrag[n] for name, *_ in laws]
            vals += [s['steps'], s['lattice']['dt_s'], s['lattice']['tau'],
                     s['physicalTime_s'], s['driverWall_s'], s['status']]
            w.writerow([('%.8g' % v) if isinstance(v, float) else v for v in vals])

    with open(os.path.join(tmp, 'segments.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['sample', 'segment', 'x_centre_m', 'particles', 'mean_fx_N_per_m'])
        for n, (means, counts) in segments.items():
            for k in range(SEGMENTS):
                w.writerow([n, k + 1, '%.6g' % ((k + 0.5) * LENGTH / SEGMENTS), counts[k],
                            '%.8g' % means[k]])

    wallTotal = time.time() - t0
    writeReport(tmp, states, drag, laws, lbmDrag, fitText, spacing, a, packTime, wallTotal)
    if not a.no_plots:
        import plotTable1   # matplotlib only when plotting
        plotTable1.plotAll(tmp)

    publish(tmp, outDir)   # all-or-nothing
    # Judged by the exact momentum balance; A dP (the seed's check) omits
    # the net momentum flux of the wakes through the ends (report.md)
    return verdict('Table 1', [st['balance']['forceOverBalance'] - 1 for st in states],
                   a.tolerance, wallTotal, outDir, 'samples', [st['sample'] for st in states],
                   'F/exact balance')


def writeReport(d, states, drag, laws, lbmDrag, fitText, spacing, a, packTime, wallTotal):
    nx, ny = round(LENGTH / spacing), round(HEIGHT / spacing)
    L = []
    L.append('# Seed paper Table 1, reproduced with lbmImb2D\n')
    L.append('Generated by `%s`; do not edit.\n' % commandLine('table1/runTable1.py'))
    L.append('Lattice %d x %d (spacing %g mm), TRT (Lambda = %g), pressure inlet/outlet, '
             'periodic in y, fixed disks with hydrodynamic diameter %g d; packings from '
             '`demPack --seed-table1` (%.1f s for all seven). Wall time of the whole run: '
             '**%.0f s** (%.1f min) for %d samples, %d steps in all%s.\n'
             % (nx, ny, spacing * 1e3, MAGIC, a.lbm_hydro_factor, packTime, wallTotal, wallTotal / 60,
                len(states), sum(st['summary']['steps'] for st in states),
                '' if not a.resume else
                ' (resumed: the samples\' own solver times add up to %.0f s)'
                % sum(st['summary']['driverWall_s'] for st in states)))
    worst = max(states, key=lambda st: abs(st['error']))
    L.append('Force balance (seed Eq. 19-20): worst |F_LBM/(A dP) - 1| = **%.3f %%** '
             '(sample %d), reported only: the runs are judged by the exact balance below '
             '(tolerance %.1f %%).\n'
             % (100 * abs(worst['error']), worst['sample'], 100 * a.tolerance))
    worstCv = max(states, key=lambda st: abs(st['balance']['forceOverBalance'] - 1))
    L.append('Exact momentum balance: the fluid between two cross-sections up to %d cells in '
             'from the inlet and the outlet (the deepest clear of particles) gives F = H (p_in - p_out) + M_in - M_out, M the '
             'integral of rho u_x^2 - 2 mu du_x/dx over the section. A dP is its first term '
             'only; the seed\'s analytic total neglects the net momentum flux, which the wakes '
             'leaving the packing make non-zero (the outflow profile is less uniform than the '
             'inflow, so more momentum leaves than enters: column "momentum out", in %% of '
             'A dP). Our force against the exact balance: worst |F/balance - 1| = **%.4f %%** '
             '(sample %d)%s.\n'
             % (BALANCE_COLUMN, 100 * abs(worstCv['balance']['forceOverBalance'] - 1),
                worstCv['sample'],
                ', i.e. the solver conserves momentum; the deviations from A dP are this exit '
                'loss, which grows with rho u^2 / dP'
                if abs(worstCv['balance']['forceOverBalance'] - 1) <= a.tolerance else
                ': MORE than the tolerance, so not only the exit loss: check these runs'))
    L.append('State: `steady` when the relative spread of total force and inlet flux over '
             '1000 steps fell below 1e-5; runs still unsteady after --max-steps (shedding '
             'wakes at the higher Reynolds numbers) are time-averaged over their last '
             '%d %% (std: standard deviation of the force in that window; drift: change of '
             'its mean between the window\'s two halves).\n' % (100 * AVERAGE_FRACTION))
    L.append('Velocities are superficial inlet velocities; U(paper) is Table 1\'s. The '
             'seed\'s packings are not published: ours have the same counts and porosities '
             'but a different arrangement, so velocities differ while the force balance '
             'must hold exactly.\n')
    L.append('| # | eps | N | d mm | i | U 1e-4 m/s | U(paper) | A dP 1e-2 N | F_LBM 1e-2 N | '
             'error % | momentum out % | F/exact - 1 % | drag_LBM 1e-2 N | steps | wall s | state |')
    L.append('|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|')
    for st in states:
        s, row = st['summary'], st['row']
        state = stateText(s)
        b = st['balance']
        L.append('| %d | %.4f | %d | %g | %g | %.4g | %s | %.4f | %.4f | %+.3f | %.3f | %+.4f | %.4f | %d | %.0f | %s |'
                 % (st['sample'], st['eps'], st['N'], st['d'] * 1e3, row['gradient'],
                    st['U'] * 1e4, row['velocity_1e-4_m_s'], st['AdP'] * 1e2,
                    s['totalForce_N_per_m'] * 1e2, 100 * st['error'],
                    -100 * b['netMomentumIn_N_per_m'] / st['AdP'],
                    100 * (b['forceOverBalance'] - 1),
                    lbmDrag[st['sample']] * 1e2, s['steps'], s['driverWall_s'], state))
    L.append('\n## Drag laws on our velocity, against our LBM drag (law / LBM)\n')
    names = [n for n, *_ in laws]
    L.append('| # | ' + ' | '.join(names) + ' |')
    L.append('|---|' + '---|' * len(names))
    for st in states:
        n = st['sample']
        L.append('| %d | ' % n + ' | '.join('%.3g' % (drag[m][n] / lbmDrag[n]) for m in names)
                 + ' |')
    L.append('\n| law | median law/LBM | min | max |')
    L.append('|---|---|---|---|')
    for m in names:
        r = sorted(drag[m][st['sample']] / lbmDrag[st['sample']] for st in states)
        L.append('| %s | %.3g | %.3g | %.3g |' % (m, median(r), r[0], r[-1]))
    L.append('\n`DiFelice` is Di Felice (1994) as published; `DiFelice_paperEvaluation` is the '
             'seed\'s evaluation of it (C_D without the square root, the sphere force taken '
             'as the force per metre on a disk), which reproduces the paper\'s column. '
             '`powerLaw_fit` is the `powerLaw` model with the c = -1 fit below '
             '(`powerLawCoeffs`): the calibration loop closed on these data.\n')
    if fitText:
        L.append('## Fit of C_D = a eps^b Re^c to our LBM drag (`dragFit`)\n')
        L.append('Seed Eq. 23: a = 28.2087, b = -7.25, c = -1, R^2 = 0.960.\n')
        L.append('```\n' + fitText.strip() + '\n```\n')
    with open(os.path.join(d, 'report.md'), 'w') as f:
        f.write('\n'.join(L) + '\n')


if __name__ == '__main__':
    sys.exit(main())
