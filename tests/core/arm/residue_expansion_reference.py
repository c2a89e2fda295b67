# Reference values of S_k(x) = Σ_n σ_n^k C_n e^(−σ_n x) by the residue series at 100 digits
# (mpmath), 260 zero pairs; for tests/core/arm/residue_expansion_test.cpp.
import sys
from mpmath import mp, mpf, mpc, sin, cos, sinh, cosh, tanh, exp, findroot, pi, sqrt
mp.dps = 100
def run(Emod, rho, Mp, Jp, xs):
    b=mpf('0.0299'); h=mpf('0.002'); l=mpf(1)
    A=b*h; I=b*h**3/12
    tau2=rho*A*l**4/(Emod*I); tb=sqrt(tau2); mu=Mp/(rho*A*l); J=Jp/(rho*A*l**3)
    def Np(B): return cos(B)+cosh(B)+J*(3*B**2*(cos(B)-cosh(B))-B**3*(sin(B)+sinh(B)))
    def D(B): return 1+cos(B)*cosh(B)-J*B**3*(cos(B)*sinh(B)+cosh(B)*sin(B))+mu*B*(cos(B)*sinh(B)-cosh(B)*sin(B))+mu*J*B**4*(1-cos(B)*cosh(B))
    def z(u): return sin(u)+cos(u)*tanh(u)+4*J*u**3*sin(u)*tanh(u)
    S=[];C=[]
    u=mpf('0.1'); f0=z(u); du=mpf('0.01')
    while len(S)<260:
        f1=z(u+du)
        if (f0<0)!=(f1<0):
            r=findroot(z,(u,u+du),solver='anderson')
            Bt=mpc(1,1)*r
            S.append(2*r**2/tb); C.append((tau2*D(Bt)/(2*r**4*Np(Bt))).real)
            if len(S)>3: du=mpf('0.5')
        u+=du; f0=f1
    for x in xs:
        x=mpf(x)
        print(Emod, rho, Mp, Jp, mp.nstr(x,6), [mp.nstr(sum(S[n]**k*C[n]*exp(-S[n]*x) for n in range(len(S))),18) for k in (-1,0,1)])
run(mpf(70e9),mpf(2700),mpf('0.1'),mpf(0),['0.0003','0.0012'])
run(mpf(210e9),mpf(7850),mpf('0.1'),mpf('0.0005'),['0.0003','0.0012'])
