#pragma once
// The FMI 2.0 co-simulation interface as the standard (FMI 2.0.x, chapters 2.1 and 4.2) defines
// it: its platform types, callback struct and function signatures, declared here from the text
// of the standard (Debian has no package with the fmi2 headers). The functions are exported
// with C linkage and default visibility; everything else of the FMU's binary is hidden.
#include <cstddef>

extern "C" {

using fmi2Component = void*;
using fmi2ComponentEnvironment = void*;
using fmi2FMUstate = void*;
using fmi2ValueReference = unsigned int;
using fmi2Real = double;
using fmi2Integer = int;
using fmi2Boolean = int;
using fmi2Char = char;
using fmi2String = const fmi2Char*;
using fmi2Byte = char;

constexpr fmi2Boolean fmi2True = 1;
constexpr fmi2Boolean fmi2False = 0;

enum fmi2Status { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending };
enum fmi2Type { fmi2ModelExchange, fmi2CoSimulation };
enum fmi2StatusKind { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated };

using fmi2CallbackLogger = void (*)(fmi2ComponentEnvironment, fmi2String instance_name, fmi2Status,
                                    fmi2String category, fmi2String message, ...);
using fmi2CallbackAllocateMemory = void* (*)(std::size_t, std::size_t);
using fmi2CallbackFreeMemory = void (*)(void*);
using fmi2StepFinished = void (*)(fmi2ComponentEnvironment, fmi2Status);

struct fmi2CallbackFunctions {
  fmi2CallbackLogger logger;
  fmi2CallbackAllocateMemory allocateMemory;
  fmi2CallbackFreeMemory freeMemory;
  fmi2StepFinished stepFinished;
  fmi2ComponentEnvironment componentEnvironment;
};

#define FTSIM_FMI2_EXPORT __attribute__((visibility("default")))

FTSIM_FMI2_EXPORT const char* fmi2GetTypesPlatform(void);
FTSIM_FMI2_EXPORT const char* fmi2GetVersion(void);
FTSIM_FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component, fmi2Boolean, std::size_t,
                                                 const fmi2String[]);
FTSIM_FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String, fmi2Type, fmi2String, fmi2String,
                                                const fmi2CallbackFunctions*, fmi2Boolean,
                                                fmi2Boolean);
FTSIM_FMI2_EXPORT void fmi2FreeInstance(fmi2Component);
FTSIM_FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real,
                                                 fmi2Boolean, fmi2Real);
FTSIM_FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component);
FTSIM_FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component);
FTSIM_FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component);
FTSIM_FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component, const fmi2ValueReference[], std::size_t,
                                         fmi2Real[]);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component, const fmi2ValueReference[], std::size_t,
                                            fmi2Integer[]);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component, const fmi2ValueReference[], std::size_t,
                                            fmi2Boolean[]);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component, const fmi2ValueReference[], std::size_t,
                                           fmi2String[]);
FTSIM_FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component, const fmi2ValueReference[], std::size_t,
                                         const fmi2Real[]);
FTSIM_FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component, const fmi2ValueReference[], std::size_t,
                                            const fmi2Integer[]);
FTSIM_FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component, const fmi2ValueReference[], std::size_t,
                                            const fmi2Boolean[]);
FTSIM_FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component, const fmi2ValueReference[], std::size_t,
                                           const fmi2String[]);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component, fmi2FMUstate*);
FTSIM_FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component, fmi2FMUstate);
FTSIM_FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component, fmi2FMUstate*);
FTSIM_FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component, fmi2FMUstate, std::size_t*);
FTSIM_FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component, fmi2FMUstate, fmi2Byte[],
                                                   std::size_t);
FTSIM_FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component, const fmi2Byte[], std::size_t,
                                                     fmi2FMUstate*);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component, const fmi2ValueReference[],
                                                          std::size_t, const fmi2ValueReference[],
                                                          std::size_t, const fmi2Real[],
                                                          fmi2Real[]);
FTSIM_FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component, const fmi2ValueReference[],
                                                         std::size_t, const fmi2Integer[],
                                                         const fmi2Real[]);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component, const fmi2ValueReference[],
                                                          std::size_t, const fmi2Integer[],
                                                          fmi2Real[]);
FTSIM_FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
FTSIM_FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component, const fmi2StatusKind, fmi2Status*);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component, const fmi2StatusKind, fmi2Real*);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component, const fmi2StatusKind,
                                                  fmi2Integer*);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component, const fmi2StatusKind,
                                                  fmi2Boolean*);
FTSIM_FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component, const fmi2StatusKind, fmi2String*);
}
