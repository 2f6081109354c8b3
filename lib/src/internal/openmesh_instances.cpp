// The one instantiation of OpenMesh's PropertyT<Vec2f> and <Vec3f> (see featurelines/types.h): GCC 12
// warns inside it (-Wmaybe-uninitialized in OpenMesh's code); this file alone is compiled
// without that warning.
#include "featurelines/types.h"

template class OpenMesh::PropertyT<OpenMesh::Vec2f>;
template class OpenMesh::PropertyT<OpenMesh::Vec3f>;
