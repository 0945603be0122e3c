#!/usr/bin/env python3
"""Independent check of the seed paper's Table 1 (validation/seedTable1/table1.csv),
written from the conventions in validation/seedTable1/README.md, not from the C++.
The findings asserted in tests/correlations/TestSeedTable1.cpp come from this script.
Run from the repository root:  python3 tests/reference/seedTable1Check.py

Part 1, per row: A dP vs the analytic total; the analytic drag as total minus the
pressure-gradient part with d or d_h; the paper's Di Felice evaluation (no sqrt)
vs its column; the correct Di Felice beside it.
Part 2, per row: deviations, and the Di Felice range spanned by the rounding of
the printed velocity (+-0.005e-4 m/s).
"""
import csv, math
rows = list(csv.DictReader(open('validation/seedTable1/table1.csv')))
L,H=0.08,0.02; rho=1000.; nu=1e-6; mu=rho*nu; g=9.81
Nmap={(0.002,'0.53'):332,(0.002,'0.70'):215,(0.002,'0.80'):144,(0.002,'0.90'):70,(0.001,'0.80'):570,(0.003,'0.80'):63,(0.004,'0.80'):35}
def chi(Re): return 3.7-0.65*math.exp(-0.5*(1.5-math.log10(Re))**2)
for r in rows:
    d=float(r['d_p_m']); i=float(r['gradient']); U=float(r['velocity_1e-4_m_s'])*1e-4
    N=Nmap[(d,r['porosity'])]; dh=0.85*d
    eps=1-N*math.pi*dh**2/4/(L*H); u=U/eps
    dP=rho*g*i*L; Ftot=H*dP
    # drag analytic: total - N V_p dP/L, V_p per unit depth = disk area
    Fp_d = N*math.pi*d**2/4*dP/L; Fp_dh=N*math.pi*dh**2/4*dP/L
    Re=rho*dh*u/mu
    Cd=(0.63+4.8/Re)**2
    Fdf=N*0.125*Cd*rho*math.pi*dh**2*u**2*eps**(1-chi(Re))
    # correct
    Res=eps*Re; Cdc=(0.63+4.8/math.sqrt(Res))**2
    Fdfc=N*0.125*Cdc*rho*math.pi*dh**2*u**2*eps**(2-chi(Res))
    print(f"{r['sample']:>2} N={N:3d} eps={eps:.5f} tot={Ftot*100:7.3f} [{r['analytic_total_1e-2N']:>7}] dragD={(Ftot-Fp_d)*100:7.3f} dragDh={(Ftot-Fp_dh)*100:7.3f} [{r['analytic_drag_1e-2N']:>7}] DF={Fdf*1e5:7.3f} [{r['difelice_drag_1e-5N']:>6}] {'OK' if abs(Fdf*1e5-float(r['difelice_drag_1e-5N']))<=0.005 else 'XX'} DFcorrect={Fdfc*1e5:.4g}")
print()
def df(N,d,U):
    dh=0.85*d; eps=1-N*math.pi*dh**2/4/(L*H); u=U/eps; Re=rho*dh*u/mu
    return N*0.125*(0.63+4.8/Re)**2*rho*math.pi*dh**2*u**2*eps**(1-chi(Re))*1e5
for r in rows:
    s=int(r['sample']); d=float(r['d_p_m']); i=float(r['gradient']); Up=float(r['velocity_1e-4_m_s'])
    N=Nmap[(d,r['porosity'])]; dh=0.85*d; eps=1-N*math.pi*dh**2/4/(L*H)
    tot=H*rho*g*i*L*100; Fp=N*math.pi*dh**2/4*rho*g*i*100
    pt=float(r['analytic_total_1e-2N']); pd=float(r['analytic_drag_1e-2N']); pdf=float(r['difelice_drag_1e-5N'])
    F=df(N,d,Up*1e-4); Flo=df(N,d,(Up-0.005)*1e-4); Fhi=df(N,d,(Up+0.005)*1e-4)
    print(f"{s:2d} tot {pt-tot:+.4f} rel {(pt-tot)/tot*100:+.3f}% | drag(ADP-Fp) {pd-(tot-Fp):+.4f} drag(printedTot-Fp) {pd-(pt-Fp):+.4f} | DF {F:.5f} dev {F-pdf:+.5f} Urange [{Flo:.5f},{Fhi:.5f}]")
