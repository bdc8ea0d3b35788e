"""Exchange with other tools: DAVE-ML, C code, FMUs, MATLAB/Simulink."""
