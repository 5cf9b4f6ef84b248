// The plugin's auto-start behaviour in the paraview GUI: gives the outputs of
// Surface Geodesic Path a display that shows them on the first Apply. ParaView
// 5.11's XML hints can choose a representation type but not a colour or a
// line width, and the default display (1 pixel, coloured by ArcLength in a
// pale map, half hidden in the surface it lies on) hides the path.
#ifndef pqSurfaceGeodesicPathDisplay_h
#define pqSurfaceGeodesicPathDisplay_h

#include <QObject>

class pqRepresentation;

class pqSurfaceGeodesicPathDisplay : public QObject
{
  Q_OBJECT

public:
  explicit pqSurfaceGeodesicPathDisplay(QObject* parent = nullptr);
  ~pqSurfaceGeodesicPathDisplay() override;

  // Called by ParaView when the plugin is loaded and unloaded.
  void startup();
  void shutdown();

private Q_SLOTS:
  // Styles a new representation of one of the filter's outputs in a render
  // view (once, when it is created: later changes by the user stay).
  void onRepresentationAdded(pqRepresentation* representation);
};

#endif
