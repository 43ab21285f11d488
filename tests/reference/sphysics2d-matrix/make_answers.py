# Writes SPHysicsGen_2D answer files for the reference matrix (a pairwise covering design).
import os
K={'gaussian':1,'quadratic':2,'cubic':3,'wendland':5}
F={'none':0,'shepard':1,'mls':2}
S={'pc':1,'sym':3}
V={'art':1,'lam':2}
L={'sc':1,'bcc':2}
cells=[
 # name, kernel, filter, filter_every, scheme, visc, visc value, lattice, box, dx, regions, h_swl, coef, cfl, hcoef, tmax, out
 ('c01_column_gaussian_none_sym_art_bcc','gaussian','none',0,'sym','art',0.2,'bcc',(2.0,1.6),0.025,[(0.025,0.6,0.025,1.0)],1.0,12,0.2,0.92,0.2,0.02),
 ('c02_column_gaussian_shepard_pc_art_sc','gaussian','shepard',25,'pc','art',0.15,'sc',(1.5,1.0),0.02,[(0.02,0.5,0.02,0.6)],0.6,15,0.25,0.9,0.15,0.015),
 ('c03_column_gaussian_mls_pc_lam_sc','gaussian','mls',40,'pc','lam',1e-6,'sc',(1.2,0.8),0.02,[(0.02,0.4,0.02,0.5)],0.5,14,0.2,1.05,0.15,0.015),
 ('c04_column_quadratic_none_sym_lam_bcc','quadratic','none',0,'sym','lam',1e-6,'bcc',(2.4,2.0),0.03,[(0.03,0.9,0.03,1.2)],1.2,10,0.2,1.0,0.18,0.02),
 ('c05_regions_quadratic_shepard_pc_lam_bcc','quadratic','shepard',30,'pc','lam',1e-6,'bcc',(2.0,1.2),0.025,[(0.025,0.4,0.025,0.8),(1.2,1.975,0.025,0.2)],0.8,14,0.15,1.1,0.25,0.025),
 ('c06_tank_quadratic_mls_pc_art_sc','quadratic','mls',20,'pc','art',0.25,'sc',(1.6,1.2),0.02,[(0.02,1.58,0.02,0.3)],0.3,16,0.2,1.2,0.6,0.05),
 ('c07_regions_cubic_none_sym_lam_sc','cubic','none',0,'sym','lam',1e-6,'sc',(1.8,1.0),0.02,[(0.02,0.3,0.02,0.6),(1.4,1.78,0.02,0.4)],0.6,10,0.3,1.3,0.2,0.02),
 ('c08_column_cubic_shepard_pc_art_sc','cubic','shepard',20,'pc','art',0.1,'sc',(2.4,2.0),0.02,[(0.02,0.6,0.02,1.0)],1.0,10,0.2,0.92,0.3,0.025),
 ('c09_regions_cubic_mls_pc_art_bcc','cubic','mls',30,'pc','art',0.2,'bcc',(2.0,1.0),0.025,[(0.025,0.5,0.025,0.7),(0.7,1.975,0.025,0.1)],0.7,16,0.25,0.95,0.25,0.025),
 ('c10_tank_wendland_none_pc_art_bcc','wendland','none',0,'pc','art',0.1,'bcc',(1.0,0.8),0.02,[(0.02,0.98,0.02,0.3)],0.3,20,0.2,0.92,0.8,0.05),
 ('c11_regions_wendland_shepard_sym_lam_sc','wendland','shepard',30,'sym','lam',1e-6,'sc',(0.8,0.6),0.015,[(0.015,0.2,0.015,0.4),(0.5,0.785,0.015,0.15)],0.4,12,0.2,1.0,0.15,0.015),
 ('c13_leakytank_wendland_none_pc_art_bcc','wendland','none',0,'pc','art',0.1,'bcc',(1.0,0.8),0.02,[(0.02,0.98,0.02,0.5)],0.5,10,0.2,0.92,0.14,0.01),
 ('c12_tank_wendland_mls_sym_art_bcc','wendland','mls',30,'sym','art',0.3,'bcc',(2.2,1.2),0.025,[(0.025,2.175,0.025,0.3)],0.3,20,0.2,1.0,0.5,0.05),
]
# The option paths the first thirteen leave out (issue 31), each with an extra: kernel
# gradient correction, a fixed dt, and periodicity in x on both lattices.
extra_cells=[
 (('c14_column_wendland_kgc_pc_art_sc','wendland','none',0,'pc','art',0.1,'sc',(1.6,1.0),0.02,[(0.02,0.5,0.02,0.6)],0.6,12,0.2,0.92,0.2,0.02), {'kgc':2}),
 (('c15_column_cubic_fixeddt_sym_art_sc','cubic','shepard',30,'sym','art',0.1,'sc',(1.2,0.8),0.02,[(0.02,0.4,0.02,0.5)],0.5,12,0.2,0.92,0.12,0.01), {'dt':'5e-05,0'}),
 (('c16_periodic_wendland_none_pc_art_sc','wendland','none',0,'pc','art',0.1,'sc',(1.0,0.6),0.02,[(0.0,1.0,0.02,0.2),(0.0,0.3,0.2,0.4)],0.4,12,0.2,0.92,0.2,0.02), {'periodic':1}),
 (('c17_periodic_wendland_mls_pc_art_bcc','wendland','mls',20,'pc','art',0.1,'bcc',(1.0,0.6),0.02,[(0.0,1.0,0.02,0.2),(0.0,0.3,0.2,0.4)],0.4,12,0.2,1.0,0.2,0.02), {'periodic':1}),
]
cells=[(c,{}) for c in cells]+extra_cells
for (name,k,f,fe,s,v,vv,l,box,dx,regions,hswl,coef,cfl,hc,tmax,out),extra in cells:
    a=[]
    a.append('0                       Starting option: 0=new')
    a.append(f'{K[k]}                       Kernel: 1=gaussian, 2=quadratic, 3=cubic, 5=Wendland')
    a.append(f'{S[s]}                       Time-stepping: 1=predictor-corrector, 3=symplectic')
    a.append(f'{F[f]}                       Density filter: 0=none, 1=Shepard, 2=MLS')
    if F[f]>0: a.append(f'{fe}                      ndt_FilterPerform')
    a.append(f"{extra.get('kgc',0)}                       Kernel correction: 0=none" + (", 2=gradient (KGC)" if 'kgc' in extra else ""))
    a.append(f'{V[v]}                       Viscosity: 1=artificial, 2=laminar')
    a.append(f'{vv:g}                     Viscosity value (alpha or kinematic viscosity)')
    a.append('0                       Vorticity printing')
    a.append('1                       Equation of state: 1=Tait')
    a.append(f'{hswl:g}                     Maximum depth h_SWL')
    a.append(f'{coef:g}                      Coefficient of speed of sound')
    a.append('2                       Boundary conditions: 2=Dalrymple (dynamic)')
    a.append('15                      ndt_DBCPerform')
    a.append('1                       Geometry: 1=BOX')
    a.append(f'{L[l]}                       Lattice: 1=SC, 2=BCC')
    a.append(f'{box[0]:g},{box[1]:g}                 Box LX,LZ')
    a.append(f'{dx:g},{dx:g}             Spacing dx,dz')
    a.append('0                       Floor inclination beta')
    a.append(f"{extra.get('periodic',0)},0,0                   Periodic X,Y,Z")
    for what in ('wall','obstacle','wavemaker','gate','floating body'):
        a.append(f'0                       Add {what}')
    a.append('2                       Initial conditions: 2=filled regions')
    a.append('0                       Correct pressure at boundaries')
    for r,(x0,x1,z0,z1) in enumerate(regions):
        a.append(f'{x0:g},{x1:g}             Region XMin,XMax')
        a.append(f'{z0:g},{z1:g}             Region ZMin,ZMax')
        a.append(f'{1 if r+1<len(regions) else 0}                       Fill a new region')
    a.append(f'{tmax:g},{out:g}               tmax, out')
    a.append('0.                      Initial time of output')
    a.append('0.0005,1.0,-1.0         Detailed recording: out_detail, start, end (off)')
    a.append(f"{extra.get('dt','0.0001,1'):<24}dt, i_var_dt")
    a.append(f'{cfl:g}                     CFL number')
    a.append(f'{hc:g}                    h = coefficient*sqrt(dx*dx+dz*dz)')
    a.append('0                       Riemann solver: 0=none')
    a.append('1                       Compiler: 1=gfortran')
    a.append('1                       Precision of XYZ: 1=single')
    os.makedirs(name, exist_ok=True)
    open(os.path.join(name,'answers.txt'),'w').write('\n'.join(a)+'\n')
print(len(cells))
