/* A tiny stand-in for MATLAB's simstruc.h (MATLAB is not available to the tests): just the
   SimStruct fields and macros the generated S-function uses, so its mdl* functions can be
   compiled and called from a C test driver. Not a Simulink emulation: sizes are recorded,
   signals are plain arrays. */
#ifndef UPSETLAB_SIMSTRUC_STUB_H
#define UPSETLAB_SIMSTRUC_STUB_H
#include <stddef.h>
typedef double real_T;
typedef int int_T;
typedef const real_T* const* InputRealPtrsType;
typedef struct { const double* pr; size_t n; } mxArray;
typedef struct {
  const mxArray* params[4];
  int nparams_expected, nparams_given;
  int ncont, ndisc, nin, nout, in_width[2], out_width[2], feedthrough, nsample;
  double* x; double* dx;
  InputRealPtrsType uptrs;
  double* y[2];
  const char* error;
} SimStruct;
#define mxGetNumberOfElements(a) ((a)->n)
#define mxGetPr(a) ((double*)(a)->pr)
#define mxIsDouble(a) ((a) != NULL)
#define ssGetSFcnParam(S, i) ((S)->params[i])
#define ssSetNumSFcnParams(S, n) ((S)->nparams_expected = (n))
#define ssGetNumSFcnParams(S) ((S)->nparams_expected)
#define ssGetSFcnParamsCount(S) ((S)->nparams_given)
#define ssSetErrorStatus(S, msg) ((S)->error = (msg))
#define ssGetErrorStatus(S) ((S)->error)
#define ssSetNumContStates(S, n) ((S)->ncont = (n))
#define ssSetNumDiscStates(S, n) ((S)->ndisc = (n))
#define ssSetNumInputPorts(S, n) ((S)->nin = (n), 1)
#define ssSetInputPortWidth(S, i, w) ((S)->in_width[i] = (w))
#define ssSetInputPortDirectFeedThrough(S, i, f) ((S)->feedthrough = (f))
#define ssSetNumOutputPorts(S, n) ((S)->nout = (n), 1)
#define ssSetOutputPortWidth(S, i, w) ((S)->out_width[i] = (w))
#define ssSetNumSampleTimes(S, n) ((S)->nsample = (n))
#define ssSetOptions(S, o) ((void)(o))
#define SS_OPTION_EXCEPTION_FREE_CODE 0
#define ssSetSampleTime(S, i, t) ((void)(t))
#define ssSetOffsetTime(S, i, t) ((void)(t))
#define CONTINUOUS_SAMPLE_TIME 0.0
#define ssGetContStates(S) ((S)->x)
#define ssGetdX(S) ((S)->dx)
#define ssGetInputPortRealSignalPtrs(S, i) ((S)->uptrs)
#define ssGetOutputPortRealSignal(S, i) ((S)->y[i])
#endif
