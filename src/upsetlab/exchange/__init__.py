"""Exchange with other tools: DAVE-ML, C code, FMUs, MATLAB/Simulink (see docs/exchange.md).

* :mod:`~upsetlab.exchange.daveml` - DAVE-ML (AIAA S-119) import with ``checkData``, export;
* :mod:`~upsetlab.exchange.codegen` - standalone C of f, outputs and Jacobians of a system;
* :mod:`~upsetlab.exchange.fmu` - FMI 2.0 Model Exchange + Co-Simulation FMUs;
* :mod:`~upsetlab.exchange.simulink` - level-2 C MEX S-function, build script, ``.mat`` files;
* :mod:`~upsetlab.exchange.nesc` - the NESC F-16 from its DAVE-ML package, DAVE-ML closed loops.

Every exporter takes any object with the System interface (``states``, ``controls``,
``params``, ``outputs``, ``nominal`` and CasADi ``x_sym, u_sym, p_sym, f_expr, y_expr`` or
``casadi_functions()``), so closed-loop systems export like aircraft.
"""
