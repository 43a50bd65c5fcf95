/* The tank (tank_model.h) behind the FMI 2.0 interface, model exchange and co-simulation
   in one binary: compiled by tests/fmu/build.py against fmpy's copy of the standard's
   headers. Functions the tank has no use for (string and integer variables, FMU states,
   input derivatives) answer fmi2Error, as the standard allows for an FMU whose model
   description does not offer them. */

#include <stdlib.h>

#include "fmi2Functions.h"
#include "tank_model.h"

typedef struct {
    Tank tank;
    fmi2CallbackFunctions callbacks;
    char name[64];
} Instance;

/* Report `tank->message` through the importer's logger; returns `status`. */
static fmi2Status fail(Instance *instance, fmi2Status status) {
    if (instance->callbacks.logger != NULL)
        instance->callbacks.logger(instance->callbacks.componentEnvironment, instance->name,
                                   status, "logStatusError", "%s", instance->tank.message);
    return status;
}

static fmi2Status refuse(Instance *instance, const char *what) {
    snprintf(instance->tank.message, sizeof instance->tank.message, "%s is not supported", what);
    return fail(instance, fmi2Error);
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    (void)c; (void)loggingOn; (void)nCategories; (void)categories;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn) {
    Instance *instance;
    (void)fmuResourceLocation; (void)visible; (void)loggingOn;
    if (functions == NULL || functions->allocateMemory == NULL || fmuGUID == NULL ||
        strcmp(fmuGUID, TANK_TOKEN) != 0)
        return NULL;
    instance = functions->allocateMemory(1, sizeof(Instance));
    if (instance == NULL)
        return NULL;
    instance->callbacks = *functions;
    snprintf(instance->name, sizeof instance->name, "%s", instanceName ? instanceName : "tank");
    tank_defaults(&instance->tank);
    instance->tank.co_simulation = fmuType == fmi2CoSimulation;
    instance->tank.mode = MODE_INSTANTIATED;
    return instance;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *instance = c;
    if (instance != NULL)
        instance->callbacks.freeMemory(instance);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined,
                               fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    Instance *instance = c;
    (void)toleranceDefined; (void)tolerance; (void)stopTimeDefined; (void)stopTime;
    instance->tank.time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    ((Instance *)c)->tank.mode = MODE_INITIALIZATION;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Tank *tank = &((Instance *)c)->tank;
    tank->h = tank->h0;
    tank_update_discrete(tank);
    tank->mode = tank->co_simulation ? MODE_STEP : MODE_EVENT;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    ((Instance *)c)->tank.mode = MODE_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    Tank *tank = &((Instance *)c)->tank;
    int co_simulation = tank->co_simulation;
    tank_defaults(tank);
    tank->co_simulation = co_simulation;
    tank->mode = MODE_INSTANTIATED;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
    Instance *instance = c;
    size_t i;
    for (i = 0; i < nvr; i++) {
        if (tank_get_real(&instance->tank, vr[i], &value[i])) {
            snprintf(instance->tank.message, sizeof instance->tank.message,
                     "no real variable has value reference %u", vr[i]);
            return fail(instance, fmi2Error);
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
    (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : refuse(c, "fmi2GetInteger");
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
    Instance *instance = c;
    size_t i;
    for (i = 0; i < nvr; i++) {
        if (vr[i] != VR_HIGH)
            return refuse(instance, "a Boolean other than high");
        value[i] = instance->tank.high ? fmi2True : fmi2False;
    }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
    (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : refuse(c, "fmi2GetString");
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
    Instance *instance = c;
    size_t i;
    for (i = 0; i < nvr; i++)
        if (tank_set_real(&instance->tank, vr[i], value[i]))
            return fail(instance, fmi2Error);
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
    (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : refuse(c, "fmi2SetInteger");
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
    (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : refuse(c, "fmi2SetBoolean");
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
    (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : refuse(c, "fmi2SetString");
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)FMUstate;
    return refuse(c, "fmi2GetFMUstate");
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    (void)FMUstate;
    return refuse(c, "fmi2SetFMUstate");
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)FMUstate;
    return refuse(c, "fmi2FreeFMUstate");
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size) {
    (void)FMUstate; (void)size;
    return refuse(c, "fmi2SerializedFMUstateSize");
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate,
                                 fmi2Byte serializedState[], size_t size) {
    (void)FMUstate; (void)serializedState; (void)size;
    return refuse(c, "fmi2SerializeFMUstate");
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[],
                                   size_t size, fmi2FMUstate *FMUstate) {
    (void)serializedState; (void)size; (void)FMUstate;
    return refuse(c, "fmi2DeSerializeFMUstate");
}

/* dvUnknown = J * dvKnown, J the partial derivatives of the unknowns by the knowns. */
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[]) {
    Instance *instance = c;
    size_t i, j;
    for (i = 0; i < nUnknown; i++) {
        dvUnknown[i] = 0.0;
        for (j = 0; j < nKnown; j++) {
            double partial;
            if (tank_partial(&instance->tank, vUnknown_ref[i], vKnown_ref[j], &partial))
                return refuse(instance, "that directional derivative");
            dvUnknown[i] += partial * dvKnown[j];
        }
    }
    return fmi2OK;
}

/* ---- model exchange ---- */

fmi2Status fmi2EnterEventMode(fmi2Component c) {
    ((Instance *)c)->tank.mode = MODE_EVENT;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *eventInfo) {
    Tank *tank = &((Instance *)c)->tank;
    tank_update_discrete(tank);
    eventInfo->newDiscreteStatesNeeded = fmi2False;
    eventInfo->terminateSimulation = fmi2False;
    eventInfo->nominalsOfContinuousStatesChanged = fmi2False;
    eventInfo->valuesOfContinuousStatesChanged = fmi2False;
    eventInfo->nextEventTimeDefined = fmi2False;
    eventInfo->nextEventTime = 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
    ((Instance *)c)->tank.mode = MODE_CONTINUOUS;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c,
                                       fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode,
                                       fmi2Boolean *terminateSimulation) {
    (void)c; (void)noSetFMUStatePriorToCurrentPoint;
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
    ((Instance *)c)->tank.time = time;
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    Instance *instance = c;
    if (nx != 1)
        return refuse(instance, "a state vector of other than 1 state");
    instance->tank.h = x[0];
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
    Instance *instance = c;
    Tank *tank = &instance->tank;
    if (nx != 1)
        return refuse(instance, "a state vector of other than 1 state");
    if (tank_overflows(tank, tank->h, tank->time))
        return fail(instance, fmi2Error);
    derivatives[0] = tank_rate(tank, tank->h);
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni) {
    Instance *instance = c;
    if (ni != 1)
        return refuse(instance, "other than 1 event indicator");
    eventIndicators[0] = instance->tank.h - instance->tank.h_high;
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    Instance *instance = c;
    if (nx != 1)
        return refuse(instance, "a state vector of other than 1 state");
    x[0] = instance->tank.h;
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx) {
    Instance *instance = c;
    if (nx != 1)
        return refuse(instance, "a state vector of other than 1 state");
    x_nominal[0] = 1.0;
    return fmi2OK;
}

/* ---- co-simulation ---- */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                       size_t nvr, const fmi2Integer order[],
                                       const fmi2Real value[]) {
    (void)vr; (void)nvr; (void)order; (void)value;
    return refuse(c, "fmi2SetRealInputDerivatives");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                        size_t nvr, const fmi2Integer order[],
                                        fmi2Real value[]) {
    (void)vr; (void)nvr; (void)order; (void)value;
    return refuse(c, "fmi2GetRealOutputDerivatives");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    Instance *instance = c;
    Tank *tank = &instance->tank;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (fabs(currentCommunicationPoint - tank->time) > 1e-9 * (1.0 + fabs(tank->time))) {
        snprintf(tank->message, sizeof tank->message,
                 "doStep from t = %.9g s, but the tank is at t = %.9g s",
                 currentCommunicationPoint, tank->time);
        return fail(instance, fmi2Error);
    }
    tank->time = currentCommunicationPoint;
    if (tank_do_step(tank, communicationStepSize))
        return fail(instance, fmi2Error);
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    return refuse(c, "fmi2CancelStep");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)s; (void)value;
    return refuse(c, "fmi2GetStatus");
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    Instance *instance = c;
    if (s != fmi2LastSuccessfulTime)
        return refuse(instance, "that fmi2GetRealStatus");
    *value = instance->tank.time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)s; (void)value;
    return refuse(c, "fmi2GetIntegerStatus");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    (void)s; (void)value;
    return refuse(c, "fmi2GetBooleanStatus");
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)s; (void)value;
    return refuse(c, "fmi2GetStringStatus");
}
