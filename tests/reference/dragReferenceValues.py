#!/usr/bin/env python3
"""Independent reference values for tests/correlations/TestDragCorrelations.cpp
(run: python3 tests/reference/dragReferenceValues.py; its output is pasted at the
end of the test file).
Written from the published formulas (NOT from the C++ headers).  Each law gives
the drag force F [N] on ONE sphere (3D laws) or F [N/m] per unit depth on one
disk (2D laws) for the interstitial slip speed w; K = F/w.
"""
import math
pi = math.pi

def sn_Cd(Re):
    # Schiller & Naumann (1933) Z. Ver. Dtsch. Ing. 77:318: Cd = 24/Re (1+0.15 Re^0.687); 0.44 Newton (Re>1000)
    return 24.0/Re*(1.0+0.15*Re**0.687) if Re < 1000.0 else 0.44

def schillerNaumann(eps, w, d, rho, mu):
    Re = rho*w*d/mu
    return 0.5*rho*w*w*(pi*d*d/4.0)*sn_Cd(Re)

def wenYu(eps, w, d, rho, mu, n=2.65):
    # Wen & Yu (1966) in Gidaspow (1994) Eq. 5.87:
    # beta = 3/4 Cd eps (1-eps) rho |u| / d * eps^-2.65, Cd(Re_s), Re_s = eps rho d |u| / mu
    Res = eps*rho*d*w/mu
    beta = 0.75*sn_Cd(Res)*eps*(1-eps)*rho*w/d*eps**(-n)
    # per-particle force: F_vol = beta w per mixture volume; (1-eps)/V_p particles per volume
    return beta*w*(pi*d**3/6.0)/(1-eps)

def ergun(eps, w, d, rho, mu, A=150.0, B=1.75):
    # Ergun (1952) Chem. Eng. Prog. 48:89: dp/L = A mu (1-e)^2 U/(e^3 d^2) + B rho (1-e) U^2/(e^3 d), U = e w (superficial)
    U = eps*w
    dpdx = A*mu*(1-eps)**2*U/(eps**3*d*d) + B*rho*(1-eps)*U*U/(eps**3*d)
    # fluid momentum balance of a fixed bed in the 'drag excludes buoyancy' form
    # (Gidaspow 1994 Eq. 5.86): beta w = eps dp/L
    beta = eps*dpdx/w
    return beta*w*(pi*d**3/6.0)/(1-eps)

def gidaspow(eps, w, d, rho, mu, switch=0.8):
    # Gidaspow (1994): Ergun for eps < 0.8, Wen-Yu for eps >= 0.8
    return ergun(eps, w, d, rho, mu) if eps < switch else wenYu(eps, w, d, rho, mu)

def huilinGidaspow(eps, w, d, rho, mu):
    # Lu Huilin, Gidaspow et al. (2003) Chem. Eng. J. 95:1: phi = 1/2 + arctan(150*1.75 (eps_s - 0.2))/pi
    phi = 0.5 + math.atan(150*1.75*((1-eps)-0.2))/pi
    return (1-phi)*wenYu(eps, w, d, rho, mu) + phi*ergun(eps, w, d, rho, mu)

def kochHill(eps, w, d, rho, mu):
    # Hill, Koch & Ladd (2001) JFM 448; Benyahia, Syamlal & O'Brien (2006) Powder Technol. 162:166:
    # beta = 18 mu eps^2 phi F/d^2, F = F0(phi) + F3(phi) Re_a  (Re_a = eps rho w (d/2)/mu, radius based; F1 term neglected)
    phi = 1-eps
    Rea = eps*rho*w*(d/2)/mu
    if phi < 0.4:
        F0 = (1 + 3*math.sqrt(phi/2) + 135/64*phi*math.log(phi) + 16.14*phi)/(1 + 0.681*phi - 8.48*phi**2 + 8.16*phi**3)
    else:
        F0 = 10*phi/eps**3
    F3 = 0.0673 + 0.212*phi + 0.0232/eps**5
    beta = 18*mu*eps**2*phi*(F0 + F3*Rea)/d**2
    return beta*w*(pi*d**3/6)/phi

def beetstra(eps, w, d, rho, mu):
    # Beetstra, van der Hoef & Kuipers (2007) AIChE J. 53:489, Eq. 12; beta = 18 mu eps phi F/d^2, Re = eps rho w d/mu
    phi = 1-eps
    Re = eps*rho*w*d/mu
    F = 10*phi/eps**2 + eps**2*(1+1.5*math.sqrt(phi)) \
        + 0.413*Re/(24*eps**2)*(1/eps + 3*eps*phi + 8.4*Re**-0.343)/(1 + 10**(3*phi)*Re**(-(1+4*phi)/2))
    beta = 18*mu*eps*phi*F/d**2
    return beta*w*(pi*d**3/6)/phi

def diFelice(eps, w, d, rho, mu):
    # Di Felice (1994) Int. J. Multiphase Flow 20:153, Eqs. 3, 11: F = F0 eps^-chi, F0 = Cd 1/2 rho U^2 pi d^2/4 on the
    # superficial U = eps w; Cd = (0.63 + 4.8/sqrt(Re))^2 (Dallavalle), Re = rho d U/mu
    U = eps*w
    Re = rho*d*U/mu
    chi = 3.7 - 0.65*math.exp(-(1.5-math.log10(Re))**2/2)
    Cd = (0.63 + 4.8/math.sqrt(Re))**2
    return Cd*0.5*rho*U*U*pi*d*d/4*eps**(-chi)

def diFeliceSeed(eps, w, d, rho, mu):
    # seed paper's Table 1 evaluation (validation/seedTable1/README.md): Cd = (0.63+4.8/Re)^2, Re = rho d w/mu (interstitial),
    # F = 1/8 Cd rho pi d^2 w^2 eps^(1-chi)
    Re = rho*d*w/mu
    chi = 3.7 - 0.65*math.exp(-(1.5-math.log10(Re))**2/2)
    return 0.125*(0.63+4.8/Re)**2*rho*pi*d*d*w*w*eps**(1-chi)

def powerLaw(eps, w, d, rho, mu, a=28.2087, b=-7.25, c=-1.0):
    # seed paper Eqs. 22-23: F_d = 1/2 rho w^2 d Cd, Cd = a eps^b Re^c, Re = rho w d/mu
    Re = rho*w*d/mu
    return 0.5*rho*w*w*d*a*eps**b*Re**c

laws = [('SchillerNaumann', schillerNaumann), ('WenYu', wenYu), ('Ergun', ergun), ('Gidaspow', gidaspow),
        ('HuilinGidaspow', huilinGidaspow), ('KochHill', kochHill), ('Beetstra', beetstra),
        ('DiFelice', diFelice), ('DiFeliceSeed', diFeliceSeed), ('proposed2D', powerLaw)]
rho, mu, d = 1000.0, 1e-3, 2e-3
points = {'P1': (0.8, 1.6e-3), 'P2': (0.5, 0.05), 'P3': (0.9, 1.0), 'P4': (0.75, 0.02)}
if __name__ == '__main__':
    for pname, (eps, w) in points.items():
        print(f'# {pname}: eps={eps} w={w} d={d} rho={rho} mu={mu}')
        for n, f in laws:
            F = f(eps, w, d, rho, mu)
            print(f'  {n:16s} F = {F:.12e}  K = {F/w:.12e}')
    # Gidaspow branches at the switch
    print('# Ergun/WenYu at eps = 0.8, P1 slip', ergun(0.8,1.6e-3,d,rho,mu)/1.6e-3, wenYu(0.8,1.6e-3,d,rho,mu)/1.6e-3)
    # powerLaw generic a=2,b=-3,c=-0.5 at P1
    print('# powerLaw a=2 b=-3 c=-0.5 P1 K =', powerLaw(0.8,1.6e-3,d,rho,mu,2,-3,-0.5)/1.6e-3)
    c = 2/math.sqrt(pi*math.sqrt(3))
    for e2 in (0.8, 0.5):
        print('# Hoomans eps3D(%g) = %.12f' % (e2, 1 - c*(1-e2)**1.5))
    # effective Cd of SchillerNaumann = Schiller-Naumann Cd itself
    print('# SN Cd at Re=3.2 (P1):', sn_Cd(rho*1.6e-3*d/mu))
