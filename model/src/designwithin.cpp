#include "perigee/model/designwithin.h"

#include "perigee/base/error.h"
#include "perigee/base/target.h"

namespace perigee::model {

DesignWithinAnswer designWithin(const DesignWithinRequest& request)
{
    DesignOptions options;
    options.maxTotalTime = request.maxTotalTime;
    DesignWithinAnswer answer;
    try {
        answer.design = designDeparture(request.problem, request.target, request.burns, options);
    } catch (const Error& e) {
        answer.error = e.message();
    }
    return answer;
}

DesignWithin::DesignWithin(QObject* parent) : QObject(parent)
{
    m_job.onResult([this](DesignWithinAnswer answer) { m_answer = std::move(answer); });
    m_job.onFinished([this] { emit finished(); });
}

DesignWithin::~DesignWithin() = default;

void DesignWithin::cancel()
{
    m_job.cancel();
    m_hasRequest = false;
    m_answer.reset();
}

void DesignWithin::start(const DesignWithinRequest& request)
{
    if (m_hasRequest && request == m_request)
        return;
    m_request = request;
    m_hasRequest = true;
    m_answer.reset();
    // designDeparture cannot stop midway: a superseded design runs out on its thread, unseen.
    m_job.run([request](QPromise<DesignWithinAnswer>& promise) {
        DesignWithinAnswer answer = designWithin(request);
        if (!promise.isCanceled())
            promise.addResult(std::move(answer));
    });
}

} // namespace perigee::model
