// Reuse of an output's VTK objects between updates, internal to the module
// (not wrapped). An update that only moves the end points makes a path of a
// few dozen points, and making the dozen VTK objects that hold it (points,
// cells, point and field arrays: 1-7 us each) cost more than filling them
// (issue 27, the fixed cost of an update). The pipeline empties the outputs
// before every RequestData; an OutputReuse, kept by the filter, keeps the
// objects it gave the last output and gives them again, refilled, when
// nobody else holds them any more. An object anyone else references (a
// downstream filter's shallow copy, a Python variable, a numpy view of an
// array) is never touched: a new one is made and kept instead.
#ifndef vtkSurfaceGeodesicOutputReuse_h
#define vtkSurfaceGeodesicOutputReuse_h

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstring>
#include <vector>

namespace vtksurfacegeodesics
{

class OutputReuse
{
public:
  // Double-precision points, n of them.
  vtkSmartPointer<vtkPoints> Points(vtkIdType n);
  // An empty cell array (the output's lines or vertex cells).
  vtkSmartPointer<vtkCellArray> Cells();

  // An array of type ArrayT named `name` with `components` x `tuples`
  // values (not set).
  template <class ArrayT>
  vtkSmartPointer<ArrayT> Array(const char* name, int components, vtkIdType tuples)
  {
    vtkSmartPointer<vtkAbstractArray>* slot = nullptr;
    for (auto& kept : this->KeptArrays)
    {
      // Its name as kept, unless whoever else holds it renamed it (to null too).
      const char* keptName = kept->GetName();
      if (keptName && std::strcmp(keptName, name) == 0)
      {
        slot = &kept;
        break;
      }
    }
    ArrayT* typed = slot ? ArrayT::SafeDownCast(*slot) : nullptr;
    if (typed && typed->GetReferenceCount() == 1 && typed->GetNumberOfComponents() == components)
    {
      typed->SetNumberOfTuples(tuples);
      typed->Modified();
      return typed;
    }
    auto made = vtkSmartPointer<ArrayT>::New();
    made->SetName(name);
    made->SetNumberOfComponents(components);
    made->SetNumberOfTuples(tuples);
    if (slot)
    {
      *slot = made;
    }
    else
    {
      this->KeptArrays.emplace_back(made);
    }
    return made;
  }

private:
  vtkSmartPointer<vtkPoints> KeptPoints;
  vtkSmartPointer<vtkCellArray> KeptCells;
  std::vector<vtkSmartPointer<vtkAbstractArray>> KeptArrays; // named
};

} // namespace vtksurfacegeodesics

#endif
