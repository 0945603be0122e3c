"""Shared pieces of the validation drivers (Table 1, sensitivity, dense data
set): the seed's setup, the lbmImb2D case, running it, the time average of
statistically steady runs, packings from demPack, drag laws from dragCalc.

Only the standard library: the drivers run with Debian's python3.
"""
import csv
import json
import math
import os
import subprocess
import sys
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))

# Seed paper, Sec. 4 (validation/seedTable1/README.md)
LENGTH, HEIGHT = 0.08, 0.02          # m
RHO, NU, G = 1000.0, 1e-6, 9.81      # kg/m3, m2/s, m/s2
MU = RHO * NU
HYDRO = 0.85                         # d_h / d
END_GAP = 3e-4                       # demPack --end-gap: disks clear of the pressure ends
AVERAGE_FRACTION = 0.25              # window of the time average, unsteady runs

# Laws evaluated on packings: (column, dragCalc law, extra options, diameter).
# 3D laws on disks as the seed evaluated them (d = d_h); the 2D power laws
# with the paper's d (their C_D and Re use d; with c = -1 the drag does not
# depend on which diameter is used).
LAWS = [
    ('SchillerNaumann', 'SchillerNaumann', [], 'dh'),
    ('DiFelice', 'DiFelice', [], 'dh'),
    ('DiFelice_paperEvaluation', 'DiFelice',
     ['-c', 'seedPaperEvaluation=true', '--disk-force', 'sphereAsDisk'], 'dh'),
    ('Gidaspow', 'Gidaspow', [], 'dh'),
    ('Ergun', 'Ergun', [], 'dh'),
    ('WenYu', 'WenYu', [], 'dh'),
    ('HuilinGidaspow', 'HuilinGidaspow', [], 'dh'),
    ('KochHill', 'KochHill', [], 'dh'),
    ('Beetstra', 'Beetstra', [], 'dh'),
    ('proposed2D', 'proposed2D', [], 'd'),
]


# TRT magic parameter of every run (src/lbm/collision/relaxation.hpp) and
# the largest relaxation time (validation/squareArray/README.md)
MAGIC = 0.01
TAU_MAX = 0.6


def fail(prog, msg, code=1):
    print('%s: error: %s' % (prog, msg), file=sys.stderr)
    sys.exit(code)


def tool(binDir, name, prog):
    path = os.path.join(binDir, name)
    if not os.access(path, os.X_OK):
        fail(prog, '%s not found in %s (build with ./Allwmake, or give --bin)' % (name, binDir))
    return path


def caseDict(gradient, packing, spacing, outDir, maxSteps, length=LENGTH, height=HEIGHT,
             hydro=HYDRO, tau=None):
    """lbmImb2D case (keys: applications/solvers/lbmImb2D, src/lbm/io/CaseConfig);
    tau: fixed relaxation time instead of the solver's rule."""
    case = {
        'domain': {'lengthX': length, 'lengthY': height, 'spacing': spacing,
                   'boundaryX': 'pressure', 'boundaryY': 'periodic'},
        'fluid': {'density': RHO, 'kinematicViscosity': NU},
        'flow': {'hydraulicGradient': gradient, 'gravity': G},
        'particles': {'file': packing, 'hydrodynamicFactor': hydro},
        # TRT with the solver's default Lambda; tau and dt chosen by the
        # solver from the density-variation bound, tau at most 0.6: the
        # IMB's drag error grows with tau (validation/squareArray)
        'lattice': {'collision': 'TRT', 'magicParameter': MAGIC,
                    'maxDensityVariation': 0.01, 'tauMax': TAU_MAX},
        'run': {'maxSteps': maxSteps, 'checkInterval': 100, 'steadyWindow': 10,
                'steadyTolerance': 1e-5, 'progressInterval': 5000},
        'output': {'directory': outDir, 'hdf5': False},
    }
    if tau is not None:
        case['lattice']['tau'] = tau
    return case


def runCase(lbm, case, runDir, label, prog, resume=False, average=True):
    """Write case.json into runDir, run lbmImb2D, return its summary (the
    totals time-averaged if the run ended unsteady at maxSteps).  resume:
    reuse a finished run of the identical case (same case.json and its
    summary present; its wall time is the solver's own) instead of running
    it again."""
    os.makedirs(runDir, exist_ok=True)
    casePath = os.path.join(runDir, 'case.json')
    out = case['output']['directory']
    summaryFile = os.path.join(out, 'summary.json')
    if resume and os.path.exists(casePath) and os.path.exists(summaryFile):
        with open(casePath) as f:
            same = json.load(f) == case
        if same:
            s = loadSummary(summaryFile, out, None, average)
            # A diverged run exited non-zero: run it again, as without --resume
            if s['status'] != 'diverged':
                return s
    with open(casePath, 'w') as f:
        json.dump(case, f, indent=2)
    if os.path.exists(summaryFile):
        os.remove(summaryFile)
    log = os.path.join(runDir, 'log.lbmImb2D')
    t0 = time.time()
    with open(log, 'w') as f:
        rc = subprocess.call([lbm, casePath], stdout=f, stderr=subprocess.STDOUT)
    wall = time.time() - t0
    if rc != 0 or not os.path.exists(summaryFile):
        with open(log) as f:
            tail = f.readlines()[-15:]
        fail(prog, '%s: lbmImb2D failed (exit %d), log %s:\n%s' % (label, rc, log, ''.join(tail)))
    return loadSummary(summaryFile, out, wall, average)


def loadSummary(summaryFile, out, wall, average=True):
    with open(summaryFile) as f:
        s = json.load(f)
    s['driverWall_s'] = s['wallTime_s'] if wall is None else wall
    if average and s['status'] == 'maxSteps':
        averageUnsteady(s, os.path.join(out, 'timeSeries.csv'))
    return s


def averageUnsteady(s, timeSeries, fraction=AVERAGE_FRACTION):
    """Statistically steady flow (shedding wakes at the higher Reynolds
    numbers never meet the steady criterion): the totals become the means
    over the last `fraction` of the run; the drift between the two halves of
    that window and the standard deviation are recorded."""
    with open(timeSeries, newline='') as f:
        ts = list(csv.DictReader(f))
    n = max(4, int(len(ts) * fraction))
    tail = ts[-n:]
    F = [float(t['Fx_N_per_m']) for t in tail]
    U = [float(t['inletVelocity_m_s']) for t in tail]

    def mean(x):
        return sum(x) / len(x)
    Fm, Um = mean(F), mean(U)
    half = n // 2
    s['averaged'] = {
        'fromStep': int(tail[0]['step']), 'toStep': int(tail[-1]['step']),
        'samples': n,
        'forceStd_rel': math.sqrt(mean([(x - Fm) ** 2 for x in F])) / abs(Fm),
        'velocityStd_rel': math.sqrt(mean([(x - Um) ** 2 for x in U])) / abs(Um),
        'forceDrift_rel': (mean(F[half:]) - mean(F[:half])) / abs(Fm),
        'velocityDrift_rel': (mean(U[half:]) - mean(U[:half])) / abs(Um),
        'lastForce_N_per_m': s['totalForce_N_per_m'],
        'lastInletVelocity_m_s': s['inletVelocity_m_s'],
    }
    # the pressure part does not change in time; the drag follows the total
    s['totalForce_N_per_m'] = Fm
    s['dragForce_N_per_m'] = Fm - s['pressureForce_N_per_m']
    s['inletVelocity_m_s'] = Um
    s['status'] = 'averaged'


def stateText(s):
    """'steady', or the averaging window with the force's std and drift."""
    if 'averaged' not in s:
        return s['status']
    av = s['averaged']
    return 'mean of steps %d-%d (std %.2g %%, drift %.2g %%)' % (
        av['fromStep'], av['toStep'], 100 * av['forceStd_rel'], 100 * av['forceDrift_rel'])


def demPack(demPackBin, out, prog, count=None, porosity=None, d=0.002, length=LENGTH,
            height=HEIGHT, seed=1, endGap=END_GAP):
    """A packing like the seed's (compaction, periodic in y, d_h = 0.85 d),
    disks kept endGap clear of the pressure ends (lbmImb2D wants 2 cells)."""
    cmd = [demPackBin, '--method', 'compaction', '--periodic', 'y', '-d', repr(d),
           '--length', repr(length), '--height', repr(height), '-f', repr(HYDRO),
           '--end-gap', repr(endGap), '-s', str(seed), '-o', out]
    if count:
        cmd += ['-n', str(count)]
    if porosity:
        cmd += ['-p', repr(porosity)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        fail(prog, 'demPack failed (%s): %s' % (' '.join(cmd), r.stderr.strip()))
    return r.stdout.strip()


def evaluateLaws(dragCalc, states, workDir, prog, laws=LAWS):
    """Drag on each packing [N/m] for every law of `laws` (dragCalc csv).
    states: dicts with key, eps, U (superficial), d, d_h, N."""
    drag = {name: {} for name, *_ in laws}
    for name, law, extra, diam in laws:
        inp = os.path.join(workDir, 'states_%s.csv' % name)
        out = os.path.join(workDir, 'drag_%s.csv' % name)
        with open(inp, 'w', newline='') as f:
            w = csv.writer(f)
            w.writerow(['row', 'alphaF', 'd', 'rho', 'mu', 'u_superficial'])
            for k, st in enumerate(states):
                d = st['d_h'] if diam == 'dh' else st['d']
                w.writerow([k, repr(st['eps']), repr(d), RHO, MU, repr(st['U'])])
        cmd = [dragCalc, 'csv', '-m', law, '--dimension', '2D', '-i', inp, '-o', out] + extra
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            fail(prog, 'dragCalc failed for %s: %s' % (name, r.stderr.strip()))
        with open(out, newline='') as f:
            for row in csv.DictReader(f):
                st = states[int(float(row['row']))]
                drag[name][st['key']] = st['N'] * float(row['force'])
    return drag


def fitDrag(dragFit, states, lbmDrag, workDir, prog):
    """dragFit on the LBM drag per disk (paper's d, u = U/eps); returns its
    printout and the path of the c = -1 powerLawCoeffs it wrote."""
    inp = os.path.join(workDir, 'fit_input.csv')
    with open(inp, 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['alphaF', 'd', 'rho', 'mu', 'u_superficial', 'force'])
        for st in states:
            w.writerow([repr(st['eps']), repr(st['d']), RHO, MU, repr(st['U']),
                        repr(lbmDrag[st['key']] / st['N'])])
    coeffs = os.path.join(workDir, 'powerLawCoeffs')
    # Run in workDir with relative names: the printout goes into reports,
    # which must not carry this machine's paths
    r = subprocess.run([os.path.abspath(dragFit), 'csv', '-i', os.path.basename(inp), '-o',
                        os.path.basename(coeffs)], capture_output=True, text=True, cwd=workDir)
    if r.returncode != 0:
        fail(prog, 'dragFit failed: ' + r.stderr.strip())
    return r.stdout, coeffs


def fittedPowerLaw(coeffsFile, name='powerLaw_fit'):
    """A LAWS entry for the powerLaw model with the coefficients of a
    dragFit powerLawCoeffs dictionary (lines 'a  value;')."""
    coeffs = {}
    with open(coeffsFile) as f:
        for line in f:
            parts = line.replace(';', ' ').split()
            if len(parts) == 2 and parts[0] in ('a', 'b', 'c'):
                coeffs[parts[0]] = parts[1]
    if sorted(coeffs) != ['a', 'b', 'c']:
        raise ValueError('%s: no a, b, c entries' % coeffsFile)
    extra = []
    for k in ('a', 'b', 'c'):
        extra += ['-c', '%s=%s' % (k, coeffs[k])]
    return (name, 'powerLaw', extra, 'd'), coeffs


def median(x):
    x = sorted(x)
    n = len(x)
    return x[n // 2] if n % 2 else 0.5 * (x[n // 2 - 1] + x[n // 2])


def publish(tmp, outDir):
    """Replace outDir by the completed folder tmp (results all-or-nothing)."""
    import shutil
    if os.path.exists(outDir):
        shutil.rmtree(outDir)
    os.rename(tmp, outDir)


def verdict(what, errors, tolerance, wall, outDir, unit='runs', labels=None,
            measure='F/(A dP)'):
    """Print the force-balance verdict (labels: names of the runs, the
    worst one is printed; measure: what the errors are relative to); exit
    code 0 (pass) or 3 (fail, or a NaN)."""
    k = max(range(len(errors)), key=lambda n: abs(errors[n]))
    ok = all(abs(e) <= tolerance for e in errors)   # a NaN fails
    print('%s: %d %s in %.0f s; worst |%s - 1| = %.3f %%%s; %s'
          % (what, len(errors), unit, wall, measure, 100 * abs(errors[k]),
             ' (sample %s)' % labels[k] if labels else '',
             'PASS' if ok else 'FAIL (tolerance %.2f %%)' % (100 * tolerance)))
    print('Results: ' + outDir)
    return 0 if ok else 3


def commandLine(script):
    """The driver's command line for a report, without machine-specific --bin."""
    args, skip = [], False
    for x in sys.argv[1:]:
        if skip:
            skip = False
        elif x == '--bin':
            skip = True
        elif not x.startswith('--bin='):
            args.append(x)
    return ' '.join(['validation/' + script] + args)


BALANCE_COLUMN = 3      # deepest section, in lattice columns from each pressure end


def momentumBalance(lbm, case, runDir, s, prog):
    """The exact x-momentum balance of the fluid between two cross-sections
    near the inlet and the outlet, from the final fields:

        F = H (p_in - p_out) + M_in - M_out,  M = integral of (rho u_x^2 - 2 mu du_x/dx) dy

    A dP is its first term only: the seed's analytic total neglects the net
    momentum flux, which the wakes leaving a packing make non-zero (their
    outflow profile is less uniform than the inflow).  Fields come from the
    run's HDF5 output, or from a restart of its checkpoint for 100 steps.
    Needs Debian's python3-h5py."""
    import h5py
    out = case['output']['directory']
    h5 = os.path.join(out, 'fields.h5')
    force = s['particleForce_N_per_m'][0]
    if not os.path.exists(h5):
        fieldsDir = os.path.join(runDir, 'fields')
        c = json.loads(json.dumps(case))
        c['run']['restartFrom'] = os.path.join(out, 'checkpoint.bin')
        c['run']['maxSteps'] = s['steps'] + 100
        c['output'] = {'directory': fieldsDir, 'hdf5': True}
        r = runCase(lbm, c, fieldsDir, runDir + ' (fields)', prog, resume=True, average=False)
        h5 = os.path.join(fieldsDir, 'fields.h5')
        force = r['particleForce_N_per_m'][0]
    with h5py.File(h5, 'r') as f:
        g = f[sorted(f.keys())[-1]]['fields']
        p, rho, ux, solid = g['p'][:], g['rho'][:], g['ux'][:], g['eps'][:]
    # the sections must cut fluid only: the deepest column up to BALANCE_COLUMN
    # clear of solid at both ends (du/dx one-sided, towards the boundary)
    nx = p.shape[1]
    clear = [k for k in range(1, BALANCE_COLUMN + 1)
             if solid[:, k].max() == 0 and solid[:, nx - 1 - k].max() == 0]
    if not clear:
        raise RuntimeError('%s: no particle-free column near the inlet and outlet' % h5)
    k = clear[-1]
    h = case['domain']['spacing']
    mu = case['fluid']['density'] * case['fluid']['kinematicViscosity']

    def flux(k, towardsBoundary):
        dudx = (ux[:, k] - ux[:, towardsBoundary]) / ((k - towardsBoundary) * h)
        return (p[:, k].sum() * h, (rho[:, k] * ux[:, k] ** 2 - 2 * mu * dudx).sum() * h)
    pIn, mIn = flux(k, k - 1)
    pOut, mOut = flux(nx - 1 - k, nx - k)
    balance = pIn - pOut + mIn - mOut
    return {'pressureTerm_N_per_m': pIn - pOut, 'netMomentumIn_N_per_m': mIn - mOut,
            'balance_N_per_m': balance, 'force_N_per_m': force,
            'forceOverBalance': force / balance, 'column': k}
