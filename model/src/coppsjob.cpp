#include "perigee/model/coppsjob.h"

#include "perigee/base/error.h"

namespace perigee::model {

CoppsAnswer computeCopps(const CoppsInput& input, int meterSamples)
{
    CoppsAnswer answer;
    try {
        input.validate();
        answer.estimate = estimateTimeToGo(input);
        answer.integrated = integrateCoppsBurn(input);
        answer.meter = deltaVRemainingMeter(input, meterSamples);
    } catch (const Error& e) {
        answer = CoppsAnswer{};
        answer.error = e.message();
    }
    return answer;
}

} // namespace perigee::model
