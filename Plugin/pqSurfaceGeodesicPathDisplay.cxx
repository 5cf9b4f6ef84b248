#include "pqSurfaceGeodesicPathDisplay.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "vtkDataObject.h"
#include "pqView.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QPointer>
#include <QTimer>

#include <cstring>

namespace
{
// Orange-red and blue: both stand out against ParaView's default white
// surface and its blue-grey background, and from each other.
const double kPathColor[3] = { 1.0, 0.27, 0.0 };
const double kEndpointColor[3] = { 0.1, 0.35, 1.0 };

void SetIfPresent(vtkSMProxy* proxy, const char* name, double value)
{
  if (proxy->GetProperty(name))
  {
    vtkSMPropertyHelper(proxy, name).Set(value);
  }
}

void SetColor(vtkSMProxy* proxy, const double color[3])
{
  for (const char* name : { "AmbientColor", "DiffuseColor" })
  {
    if (proxy->GetProperty(name))
    {
      vtkSMPropertyHelper(proxy, name).Set(color, 3);
    }
  }
}

// Solid colour: no colour array (the path carries ArcLength as its active
// scalars, which ParaView would otherwise colour by).
void SetSolidColor(pqDataRepresentation* representation, const double color[3])
{
  vtkSMProxy* proxy = representation->getProxy();
  pqView* view = representation->getView();
  if (view && proxy->GetProperty("LookupTable") &&
    vtkSMPropertyHelper(proxy, "LookupTable").GetAsProxy())
  {
    vtkSMPVRepresentationProxy::SetScalarBarVisibility(proxy, view->getProxy(), false);
  }
  if (proxy->GetProperty("ColorArrayName"))
  {
    vtkSMPropertyHelper(proxy, "ColorArrayName").SetInputArrayToProcess(vtkDataObject::POINT, "");
  }
  SetColor(proxy, color);
}

void Style(pqDataRepresentation* representation)
{
  pqOutputPort* port = representation->getOutputPortFromInput();
  pqPipelineSource* source = port ? port->getSource() : nullptr;
  if (!source || std::strcmp(source->getProxy()->GetXMLName(), "SurfaceGeodesicPath") != 0)
  {
    return;
  }
  vtkSMProxy* proxy = representation->getProxy();
  switch (port->getPortNumber())
  {
    case 0: // the path
      if (!proxy->GetProperty("LineWidth"))
      {
        return; // not a geometry representation (a spreadsheet, a chart)
      }
      SetSolidColor(representation, kPathColor);
      SetIfPresent(proxy, "LineWidth", 4.0);
      SetIfPresent(proxy, "RenderLinesAsTubes", 1);
      // Drawn over the surface it lies in, not z-fighting with it.
      SetIfPresent(proxy, "Ambient", 0.3);
      break;
    case 1: // the length annotation (TextSourceRepresentation)
      if (proxy->GetProperty("WindowLocation"))
      {
        vtkSMPropertyHelper(proxy, "WindowLocation").Set("Upper Center");
      }
      SetIfPresent(proxy, "FontSize", 22);
      break;
    case 2: // the endpoints
      if (!proxy->GetProperty("PointSize"))
      {
        return;
      }
      SetSolidColor(representation, kEndpointColor);
      SetIfPresent(proxy, "PointSize", 14.0);
      SetIfPresent(proxy, "RenderPointsAsSpheres", 1);
      break;
    default:
      return;
  }
  proxy->UpdateVTKObjects();
  representation->renderViewEventually();
}
} // namespace

pqSurfaceGeodesicPathDisplay::pqSurfaceGeodesicPathDisplay(QObject* parent)
  : QObject(parent)
{
}

pqSurfaceGeodesicPathDisplay::~pqSurfaceGeodesicPathDisplay() = default;

void pqSurfaceGeodesicPathDisplay::startup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::representationAdded, this,
    &pqSurfaceGeodesicPathDisplay::onRepresentationAdded);
}

void pqSurfaceGeodesicPathDisplay::shutdown()
{
  if (pqApplicationCore* core = pqApplicationCore::instance())
  {
    QObject::disconnect(core->getServerManagerModel(), nullptr, this, nullptr);
  }
}

void pqSurfaceGeodesicPathDisplay::onRepresentationAdded(pqRepresentation* added)
{
  auto* representation = qobject_cast<pqDataRepresentation*>(added);
  if (!representation)
  {
    return; // not the display of a pipeline output
  }
  // The representation is announced while ParaView still initialises it
  // (inherited properties, colouring by the active scalars): style it once
  // that is done, in the next pass of the event loop.
  QPointer<pqDataRepresentation> guarded(representation);
  QTimer::singleShot(0, this, [guarded]() {
    if (guarded)
    {
      Style(guarded);
    }
  });
}
