#include "perigee/io/j2_model.h"

namespace perigee::io {

J2Model resolveJ2(const std::string& bodyKey, const J2Choice& choice)
{
    J2Model model;
    model.bodyModel = bodyKey.empty() ? nullptr : findOblateness(bodyKey);
    switch (choice.kind) {
    case J2Choice::Kind::BodyModel:
        model.source = model.bodyModel ? J2Source::BodyModel : J2Source::NoModel;
        if (model.bodyModel) {
            model.j2 = model.bodyModel->j2;
            model.referenceRadius = model.bodyModel->referenceRadius;
        }
        break;
    case J2Choice::Kind::Off: model.source = J2Source::Off; break;
    case J2Choice::Kind::Value:
        model.source = J2Source::Custom;
        model.j2 = choice.value;
        if (choice.referenceRadius)
            model.referenceRadius = *choice.referenceRadius;
        else if (model.bodyModel)
            model.referenceRadius = model.bodyModel->referenceRadius;
        break;
    }
    return model;
}

} // namespace perigee::io
