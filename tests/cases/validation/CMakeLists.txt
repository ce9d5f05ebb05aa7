# Small versions of the immersed-boundary validation tutorials
# (tutorials/validation/*; each writes validation.json).
set(run ${CMAKE_CURRENT_SOURCE_DIR}/runValidation)
set(work ${CMAKE_CURRENT_BINARY_DIR})

# Density ratio 1: at rest for 1000 steps; a moving sphere stays stable and
# conserves the momentum of fluid + particle
add_test(NAME validation.densityRatioOne
         COMMAND ${run} ${work}/densityRatioOne densityRatioOne -steps 1000)
# Neutrally buoyant sphere in plane Couette flow: spin gammaDot/2 within 3 %,
# no drift beyond 0.01 d (1 strain unit here; the tutorial runs 5)
add_test(NAME validation.shearRotation
         COMMAND ${run} ${work}/shearRotation shearRotation -strain 1)
# Two spheres across processor and cyclic boundaries: 2 ranks == serial
add_test(NAME validation.parallelPeriodic
         COMMAND ${run} ${work}/parallelPeriodic parallelPeriodic -steps 100)
# The x-z split of the shear-cell tutorials on 4 ranks, (2 1 2): sphere 0
# where the x and z cuts meet. With the linear solvers converged to round-off
# (1e-17) the trajectories equal the serial ones to 1e-10 (measured 6.5e-12;
# at the default 1e-14 the solvers' decomposition-dependent remainder gives
# 1e-8)
add_test(NAME validation.parallelPeriodic.xzSplit
         COMMAND ${run} ${work}/parallelPeriodicXZ parallelPeriodic -steps 100
                 -decomposition "(2 1 2)" -solverTolerance 1e-17 -trajectoryTolerance 1e-10)

# Stokes drag in a simple-cubic array vs Zick & Homsy (1982), c = 0.027 and
# 0.125, within 5 %, at d/h = 8 (the tutorial's default is 10; the forcing
# radius shift was calibrated on c = 0.027 at d/h = 10 only)
add_test(NAME validation.zickHomsy
         COMMAND ${run} ${work}/zickHomsy zickHomsy -dOverH 8)
# ten Cate settling sphere, Re = 1.5, at D/h = 6 and up to t = 1 s (the
# tutorial runs D/h = 12 to 1.5 s): maximum settling velocity within 5 %
add_test(NAME validation.tenCate
         COMMAND ${run} ${work}/tenCate tenCate -dOverH 6 -endTime 1.0)

# The viscous regime (issue: semi-implicit coupling, viscous number):
# Zick & Homsy at nu dt/h^2 = 100 and 1000 (20 steps, three pressure
# correctors) within 5 %; a neutrally buoyant sphere in Couette flow at
# Re_p = 0.01 with deltaT = 20 rotational response times (semi-implicit
# coupling; the explicit one diverges above ~1.8) spins at gammaDot/2 within
# 3 %, no drift beyond 0.01 d, 1 strain unit
add_test(NAME validation.zickHomsy.viscousNumber100
         COMMAND ${run} ${work}/zickHomsyV100 zickHomsy -dOverH 8 -viscousNumber 100)
add_test(NAME validation.zickHomsy.viscousNumber1000
         COMMAND ${run} ${work}/zickHomsyV1000 zickHomsy -dOverH 8 -viscousNumber 1000)
add_test(NAME validation.shearRotation.largeStep
         COMMAND ${run} ${work}/shearRotationLargeStep shearRotation -strain 1 -Re 0.01 -responseTimes 20)

# A sphere decaying in fluid at rest (d/h = 6), rho_p/rho_f = 1 and 8, at
# deltaT = 10 translational response times (issue 9 item 2): the semi-
# implicit coupling with couplingRelaxation backwardEuler and coupling
# iterations, the first step in 10 start-up sub-steps (startUpSubSteps).
# Within 3 % of u0 of the explicit small-step run at every large step, the
# decay monotone at every step written (sub-steps included), and the box's
# momentum balance at the end (doc/immersedBoundary.md)
add_test(NAME validation.sphereDecay
         COMMAND ${run} ${work}/sphereDecay sphereDecay -cells 24 -duration 40)
add_test(NAME validation.sphereDecay.densityRatio8
         COMMAND ${run} ${work}/sphereDecay8 sphereDecay -cells 24 -duration 40 -densityRatio 8)

# A steel sphere rebounding on a wall in silicone oil, Gondret, Lance & Petit
# 2002, St = 27, at D/h = 8 (the tutorial's default is 10): first rebound peak
# within 15 % of the measured 0.33 D (doc/wetCollision.md)
add_test(NAME validation.wetCollision
         COMMAND ${run} ${work}/wetCollision wetCollision -dOverH 8 -require peak -tolerance 0.15)
# The same at Gondret et al.'s St = 152 (set-up B, D = 3 mm), D/h = 8: first
# peak within 15 % of the measured 2.49 D (session 7: 2.75 D) and e_wet/e_dry
# within 0.1 of exp(-19/St), the curve through Gondret's two trajectories
# (0.812 against 0.884)
add_test(NAME validation.wetCollision.setupB
         COMMAND ${run} ${work}/wetCollisionB wetCollision -setup B -dOverH 8 -require both -tolerance 0.15)

set_tests_properties(validation.densityRatioOne validation.shearRotation
    validation.zickHomsy validation.tenCate validation.zickHomsy.viscousNumber100
    validation.zickHomsy.viscousNumber1000 validation.shearRotation.largeStep
    validation.sphereDecay validation.sphereDecay.densityRatio8
    validation.wetCollision validation.wetCollision.setupB
    PROPERTIES TIMEOUT 600)
set_tests_properties(validation.parallelPeriodic validation.parallelPeriodic.xzSplit
    PROPERTIES TIMEOUT 600 PROCESSORS 2)
