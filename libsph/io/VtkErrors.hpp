#pragma once
// Description
//     The first error (and, where asked, warning) a VTK object reports, kept as text so that it
//     reaches the user as an Error naming the file instead of as console output.

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkSmartPointer.h>

#include <string>

namespace sph {

struct VtkErrors {
    std::string message;
    vtkSmartPointer<vtkCallbackCommand> callback = vtkSmartPointer<vtkCallbackCommand>::New();
    explicit VtkErrors(vtkObject* object, bool warnings = false) {
        callback->SetClientData(this);
        callback->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
            auto* self = static_cast<VtkErrors*>(client);
            if (self->message.empty() && data) self->message = static_cast<const char*>(data);
        });
        object->AddObserver(vtkCommand::ErrorEvent, callback);
        if (warnings) object->AddObserver(vtkCommand::WarningEvent, callback);
    }
};

}  // namespace sph
