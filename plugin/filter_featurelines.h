// MeshLab 2020.09 filter plugin: "Extract Feature Lines from Point Cloud", and the same with
// all parameters.
//
// A thin wrapper of featurelines::extract_feature_lines (Demarsin et al. 2005, Algorithm 1):
// the current layer's vertices go in, a new edge layer "Feature lines" comes out, and the
// input points are optionally coloured by segment. No part of the algorithm lives here.
// MeshLab 2020.09's dialog has no collapsible group, and 19 parameters push its Apply
// button off a 1366x768 screen: the first filter shows the few a user tunes (the table's
// basic group), the second every parameter.
#pragma once

#include <common/interfaces.h>

class FilterFeatureLinesPlugin : public QObject, public MeshFilterInterface {
  Q_OBJECT
  MESHLAB_PLUGIN_IID_EXPORTER(MESH_FILTER_INTERFACE_IID)
  Q_INTERFACES(MeshFilterInterface)

 public:
  enum { FP_EXTRACT_FEATURE_LINES, FP_EXTRACT_FEATURE_LINES_ALL_PARAMETERS };

  FilterFeatureLinesPlugin();

  QString pluginName() const override;
  QString filterName(FilterIDType filter) const override;
  QString filterInfo(FilterIDType filter) const override;
  FilterClass getClass(QAction* action) override;
  FILTER_ARITY filterArity(QAction* action) const override;
  int getRequirements(QAction* action) override;
  int getPreConditions(QAction* action) const override;
  int postCondition(QAction* action) const override;
  // meshlabserver calls the MeshDocument overload even when no layer is open; the base
  // class's version would dereference the missing current mesh. The parameters do not
  // depend on the mesh (angles, counts and relative factors only), so both overloads give
  // the same list.
  void initParameterSet(QAction* action, MeshDocument& md, RichParameterList& parameters) override;
  void initParameterSet(QAction* action, MeshModel& m, RichParameterList& parameters) override;
  bool applyFilter(QAction* action, MeshDocument& md, const RichParameterList& parameters,
                   vcg::CallBackPos* cb) override;

 private:
  void addParameters(QAction* action, RichParameterList& parameters);
  bool extractFeatureLines(QAction* action, MeshDocument& md,
                           const RichParameterList& parameters, vcg::CallBackPos* cb);
  // Sets errorMessage and logs it (meshlabserver prints only "Problem with filter").
  bool fail(QAction* action, const QString& reason);
};
