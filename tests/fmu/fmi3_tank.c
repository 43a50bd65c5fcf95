/* The tank (tank_model.h) behind the FMI 3.0 interface, model exchange and co-simulation
   in one binary: compiled by tests/fmu/build.py against fmpy's copy of the standard's
   headers. The tank's variables are Float64 (time, the level, flows, parameters) and one
   Boolean (the alarm `high`); the other variable types, clocks, FMU states, scheduled
   execution and the configuration mode answer fmi3Error, as the standard allows for an
   FMU whose model description does not offer them. */

#include <stdlib.h>

#include "fmi3Functions.h"
#include "tank_model.h"

typedef struct {
    Tank tank;
    fmi3InstanceEnvironment environment;
    fmi3LogMessageCallback log;
} Instance;

/* Report `tank->message` through the importer's logger; returns `status`. */
static fmi3Status fail(Instance *instance, fmi3Status status) {
    if (instance->log != NULL)
        instance->log(instance->environment, status, "logStatusError", instance->tank.message);
    return status;
}

static fmi3Status refuse(Instance *instance, const char *what) {
    snprintf(instance->tank.message, sizeof instance->tank.message, "%s is not supported", what);
    return fail(instance, fmi3Error);
}

static Instance *instantiate(fmi3String token, fmi3InstanceEnvironment environment,
                             fmi3LogMessageCallback log, int co_simulation) {
    Instance *instance;
    if (token == NULL || strcmp(token, TANK_TOKEN) != 0)
        return NULL;
    instance = calloc(1, sizeof(Instance));
    if (instance == NULL)
        return NULL;
    instance->environment = environment;
    instance->log = log;
    tank_defaults(&instance->tank);
    instance->tank.co_simulation = co_simulation;
    instance->tank.mode = MODE_INSTANTIATED;
    return instance;
}

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn,
                               size_t nCategories, const fmi3String categories[]) {
    (void)instance; (void)loggingOn; (void)nCategories; (void)categories;
    return fmi3OK;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible,
                                          fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
    (void)instanceName; (void)resourcePath; (void)visible; (void)loggingOn;
    return instantiate(instantiationToken, instanceEnvironment, logMessage, 0);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible,
                                         fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
                                         fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate) {
    (void)instanceName; (void)resourcePath; (void)visible; (void)loggingOn;
    (void)earlyReturnAllowed; (void)requiredIntermediateVariables;
    (void)nRequiredIntermediateVariables; (void)intermediateUpdate;
    if (eventModeUsed)
        return NULL;      /* the model description offers no event mode for co-simulation */
    return instantiate(instantiationToken, instanceEnvironment, logMessage, 1);
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName,
                                               fmi3String instantiationToken,
                                               fmi3String resourcePath, fmi3Boolean visible,
                                               fmi3Boolean loggingOn,
                                               fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage,
                                               fmi3ClockUpdateCallback clockUpdate,
                                               fmi3LockPreemptionCallback lockPreemption,
                                               fmi3UnlockPreemptionCallback unlockPreemption) {
    (void)instanceName; (void)instantiationToken; (void)resourcePath; (void)visible;
    (void)loggingOn; (void)instanceEnvironment; (void)logMessage; (void)clockUpdate;
    (void)lockPreemption; (void)unlockPreemption;
    return NULL;
}

void fmi3FreeInstance(fmi3Instance instance) {
    free(instance);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined,
                                       fmi3Float64 tolerance, fmi3Float64 startTime,
                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    Tank *tank = &((Instance *)instance)->tank;
    (void)toleranceDefined; (void)tolerance; (void)stopTimeDefined; (void)stopTime;
    tank->time = startTime;
    tank->mode = MODE_INITIALIZATION;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    Tank *tank = &((Instance *)instance)->tank;
    tank->h = tank->h0;
    tank_update_discrete(tank);
    tank->mode = tank->co_simulation ? MODE_STEP : MODE_EVENT;
    return fmi3OK;
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
    ((Instance *)instance)->tank.mode = MODE_EVENT;
    return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
    ((Instance *)instance)->tank.mode = MODE_TERMINATED;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance) {
    Tank *tank = &((Instance *)instance)->tank;
    int co_simulation = tank->co_simulation;
    tank_defaults(tank);
    tank->co_simulation = co_simulation;
    tank->mode = MODE_INSTANTIATED;
    return fmi3OK;
}

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, fmi3Float64 values[], size_t nValues) {
    Instance *self = instance;
    size_t i;
    if (nValues != nValueReferences)
        return refuse(self, "an array variable");
    for (i = 0; i < nValueReferences; i++) {
        if (tank_get_real(&self->tank, valueReferences[i], &values[i])) {
            snprintf(self->tank.message, sizeof self->tank.message,
                     "no Float64 variable has value reference %u", valueReferences[i]);
            return fail(self, fmi3Error);
        }
    }
    return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, const fmi3Float64 values[], size_t nValues) {
    Instance *self = instance;
    size_t i;
    if (nValues != nValueReferences)
        return refuse(self, "an array variable");
    for (i = 0; i < nValueReferences; i++)
        if (tank_set_real(&self->tank, valueReferences[i], values[i]))
            return fail(self, fmi3Error);
    return fmi3OK;
}

fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, fmi3Boolean values[], size_t nValues) {
    Instance *self = instance;
    size_t i;
    if (nValues != nValueReferences)
        return refuse(self, "an array variable");
    for (i = 0; i < nValueReferences; i++) {
        if (valueReferences[i] != VR_HIGH)
            return refuse(self, "a Boolean other than high");
        values[i] = self->tank.high != 0;
    }
    return fmi3OK;
}

fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, const fmi3Boolean values[], size_t nValues) {
    (void)valueReferences; (void)values; (void)nValues;
    return nValueReferences == 0 ? fmi3OK : refuse(instance, "fmi3SetBoolean");
}

/* The variable types the tank has none of: nothing to get or set. */
#define NO_VARIABLES(get, set, type)                                                        \
    fmi3Status get(fmi3Instance instance, const fmi3ValueReference valueReferences[],      \
                   size_t nValueReferences, type values[], size_t nValues) {               \
        (void)valueReferences; (void)values; (void)nValues;                                \
        return nValueReferences == 0 ? fmi3OK : refuse(instance, #get);                    \
    }                                                                                      \
    fmi3Status set(fmi3Instance instance, const fmi3ValueReference valueReferences[],      \
                   size_t nValueReferences, const type values[], size_t nValues) {         \
        (void)valueReferences; (void)values; (void)nValues;                                \
        return nValueReferences == 0 ? fmi3OK : refuse(instance, #set);                    \
    }

NO_VARIABLES(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32)
NO_VARIABLES(fmi3GetInt8, fmi3SetInt8, fmi3Int8)
NO_VARIABLES(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8)
NO_VARIABLES(fmi3GetInt16, fmi3SetInt16, fmi3Int16)
NO_VARIABLES(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16)
NO_VARIABLES(fmi3GetInt32, fmi3SetInt32, fmi3Int32)
NO_VARIABLES(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32)
NO_VARIABLES(fmi3GetInt64, fmi3SetInt64, fmi3Int64)
NO_VARIABLES(fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64)
NO_VARIABLES(fmi3GetString, fmi3SetString, fmi3String)

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                         size_t nValueReferences, size_t valueSizes[], fmi3Binary values[],
                         size_t nValues) {
    (void)valueReferences; (void)valueSizes; (void)values; (void)nValues;
    return nValueReferences == 0 ? fmi3OK : refuse(instance, "fmi3GetBinary");
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                         size_t nValueReferences, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues) {
    (void)valueReferences; (void)valueSizes; (void)values; (void)nValues;
    return nValueReferences == 0 ? fmi3OK : refuse(instance, "fmi3SetBinary");
}

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, fmi3Clock values[]) {
    (void)valueReferences; (void)values;
    return nValueReferences == 0 ? fmi3OK : refuse(instance, "fmi3GetClock");
}

fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, const fmi3Clock values[]) {
    (void)valueReferences; (void)values;
    return nValueReferences == 0 ? fmi3OK : refuse(instance, "fmi3SetClock");
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance,
                                               fmi3ValueReference valueReference,
                                               size_t *nDependencies) {
    (void)valueReference; (void)nDependencies;
    return refuse(instance, "fmi3GetNumberOfVariableDependencies");
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[],
                                       fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[],
                                       fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies) {
    (void)dependent; (void)elementIndicesOfDependent; (void)independents;
    (void)elementIndicesOfIndependents; (void)dependencyKinds; (void)nDependencies;
    return refuse(instance, "fmi3GetVariableDependencies");
}

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    (void)FMUState;
    return refuse(instance, "fmi3GetFMUState");
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) {
    (void)FMUState;
    return refuse(instance, "fmi3SetFMUState");
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    (void)FMUState;
    return refuse(instance, "fmi3FreeFMUState");
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState,
                                      size_t *size) {
    (void)FMUState; (void)size;
    return refuse(instance, "fmi3SerializedFMUStateSize");
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState,
                                 fmi3Byte serializedState[], size_t size) {
    (void)FMUState; (void)serializedState; (void)size;
    return refuse(instance, "fmi3SerializeFMUState");
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[],
                                   size_t size, fmi3FMUState *FMUState) {
    (void)serializedState; (void)size; (void)FMUState;
    return refuse(instance, "fmi3DeserializeFMUState");
}

/* sensitivity = J * seed, J the partial derivatives of the unknowns by the knowns. */
fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[],
                                        size_t nUnknowns, const fmi3ValueReference knowns[],
                                        size_t nKnowns, const fmi3Float64 seed[], size_t nSeed,
                                        fmi3Float64 sensitivity[], size_t nSensitivity) {
    Instance *self = instance;
    size_t i, j;
    if (nSeed != nKnowns || nSensitivity != nUnknowns)
        return refuse(self, "an array variable");
    for (i = 0; i < nUnknowns; i++) {
        sensitivity[i] = 0.0;
        for (j = 0; j < nKnowns; j++) {
            double partial;
            if (tank_partial(&self->tank, unknowns[i], knowns[j], &partial))
                return refuse(self, "that directional derivative");
            sensitivity[i] += partial * seed[j];
        }
    }
    return fmi3OK;
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[],
                                    size_t nUnknowns, const fmi3ValueReference knowns[],
                                    size_t nKnowns, const fmi3Float64 seed[], size_t nSeed,
                                    fmi3Float64 sensitivity[], size_t nSensitivity) {
    (void)unknowns; (void)nUnknowns; (void)knowns; (void)nKnowns; (void)seed; (void)nSeed;
    (void)sensitivity; (void)nSensitivity;
    return refuse(instance, "fmi3GetAdjointDerivative");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
    return refuse(instance, "fmi3EnterConfigurationMode");
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
    return refuse(instance, "fmi3ExitConfigurationMode");
}

fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                  size_t nValueReferences, fmi3Float64 intervals[],
                                  fmi3IntervalQualifier qualifiers[]) {
    (void)valueReferences; (void)nValueReferences; (void)intervals; (void)qualifiers;
    return refuse(instance, "fmi3GetIntervalDecimal");
}

fmi3Status fmi3GetIntervalFraction(fmi3Instance instance,
                                   const fmi3ValueReference valueReferences[],
                                   size_t nValueReferences, fmi3UInt64 counters[],
                                   fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[]) {
    (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions;
    (void)qualifiers;
    return refuse(instance, "fmi3GetIntervalFraction");
}

fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                               size_t nValueReferences, fmi3Float64 shifts[]) {
    (void)valueReferences; (void)nValueReferences; (void)shifts;
    return refuse(instance, "fmi3GetShiftDecimal");
}

fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                size_t nValueReferences, fmi3UInt64 counters[],
                                fmi3UInt64 resolutions[]) {
    (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions;
    return refuse(instance, "fmi3GetShiftFraction");
}

fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                  size_t nValueReferences, const fmi3Float64 intervals[]) {
    (void)valueReferences; (void)nValueReferences; (void)intervals;
    return refuse(instance, "fmi3SetIntervalDecimal");
}

fmi3Status fmi3SetIntervalFraction(fmi3Instance instance,
                                   const fmi3ValueReference valueReferences[],
                                   size_t nValueReferences, const fmi3UInt64 counters[],
                                   const fmi3UInt64 resolutions[]) {
    (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions;
    return refuse(instance, "fmi3SetIntervalFraction");
}

fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                               size_t nValueReferences, const fmi3Float64 shifts[]) {
    (void)valueReferences; (void)nValueReferences; (void)shifts;
    return refuse(instance, "fmi3SetShiftDecimal");
}

fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                size_t nValueReferences, const fmi3UInt64 counters[],
                                const fmi3UInt64 resolutions[]) {
    (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions;
    return refuse(instance, "fmi3SetShiftFraction");
}

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
    tank_update_discrete(&((Instance *)instance)->tank);
    return fmi3OK;
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation,
                                    fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged,
                                    fmi3Boolean *nextEventTimeDefined,
                                    fmi3Float64 *nextEventTime) {
    tank_update_discrete(&((Instance *)instance)->tank);
    *discreteStatesNeedUpdate = fmi3False;
    *terminateSimulation = fmi3False;
    *nominalsOfContinuousStatesChanged = fmi3False;
    *valuesOfContinuousStatesChanged = fmi3False;
    *nextEventTimeDefined = fmi3False;
    *nextEventTime = 0.0;
    return fmi3OK;
}

/* ---- model exchange ---- */

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
    ((Instance *)instance)->tank.mode = MODE_CONTINUOUS;
    return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance,
                                       fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode,
                                       fmi3Boolean *terminateSimulation) {
    (void)instance; (void)noSetFMUStatePriorToCurrentPoint;
    *enterEventMode = fmi3False;
    *terminateSimulation = fmi3False;
    return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time) {
    ((Instance *)instance)->tank.time = time;
    return fmi3OK;
}

fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 continuousStates[],
                                   size_t nContinuousStates) {
    Instance *self = instance;
    if (nContinuousStates != 1)
        return refuse(self, "a state vector of other than 1 state");
    self->tank.h = continuousStates[0];
    return fmi3OK;
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[],
                                             size_t nContinuousStates) {
    Instance *self = instance;
    Tank *tank = &self->tank;
    if (nContinuousStates != 1)
        return refuse(self, "a state vector of other than 1 state");
    if (tank_overflows(tank, tank->h, tank->time))
        return fail(self, fmi3Error);
    derivatives[0] = tank_rate(tank, tank->h);
    return fmi3OK;
}

fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[],
                                  size_t nEventIndicators) {
    Instance *self = instance;
    if (nEventIndicators != 1)
        return refuse(self, "other than 1 event indicator");
    eventIndicators[0] = self->tank.h - self->tank.h_high;
    return fmi3OK;
}

fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 continuousStates[],
                                   size_t nContinuousStates) {
    Instance *self = instance;
    if (nContinuousStates != 1)
        return refuse(self, "a state vector of other than 1 state");
    continuousStates[0] = self->tank.h;
    return fmi3OK;
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[],
                                             size_t nContinuousStates) {
    Instance *self = instance;
    if (nContinuousStates != 1)
        return refuse(self, "a state vector of other than 1 state");
    nominals[0] = 1.0;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *nEventIndicators) {
    (void)instance;
    *nEventIndicators = 1;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *nContinuousStates) {
    (void)instance;
    *nContinuousStates = 1;
    return fmi3OK;
}

/* ---- co-simulation ---- */

fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
    ((Instance *)instance)->tank.mode = MODE_STEP;
    return fmi3OK;
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance,
                                    const fmi3ValueReference valueReferences[],
                                    size_t nValueReferences, const fmi3Int32 orders[],
                                    fmi3Float64 values[], size_t nValues) {
    (void)valueReferences; (void)nValueReferences; (void)orders; (void)values; (void)nValues;
    return refuse(instance, "fmi3GetOutputDerivatives");
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize,
                      fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation,
                      fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime) {
    Instance *self = instance;
    Tank *tank = &self->tank;
    (void)noSetFMUStatePriorToCurrentPoint;
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = tank->time;
    if (fabs(currentCommunicationPoint - tank->time) > 1e-9 * (1.0 + fabs(tank->time))) {
        snprintf(tank->message, sizeof tank->message,
                 "doStep from t = %.9g s, but the tank is at t = %.9g s",
                 currentCommunicationPoint, tank->time);
        return fail(self, fmi3Error);
    }
    tank->time = currentCommunicationPoint;
    if (tank_do_step(tank, communicationStepSize))
        return fail(self, fmi3Error);
    *lastSuccessfulTime = tank->time;
    return fmi3OK;
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime) {
    (void)clockReference; (void)activationTime;
    return refuse(instance, "fmi3ActivateModelPartition");
}
