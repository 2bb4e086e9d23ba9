#pragma once
// OpenBLAS (loaded with Ceres' SuiteSparse and OpenCV, though no simulation calls it) starts
// its worker threads when it is loaded, and they spin for ~2^28 cycles (~0.1 s of a second
// core) waiting for work before they sleep: 40-90 % more CPU time for a short ftsim run, and a
// core taken from the other runs of a batch. stop_idle_blas_threads() ends them (OpenBLAS's own
// blas_thread_shutdown_, which its fork handler calls; a later BLAS call starts them again). A
// no-op where the BLAS is not OpenBLAS.
namespace ftsim {

void stop_idle_blas_threads();

}  // namespace ftsim
