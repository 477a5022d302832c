#include "fixedMotion.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace bodyMotions
{
    defineTypeNameAndDebug(fixed, 0);
    addToRunTimeSelectionTable(bodyMotion, fixed, dictionary);
}
}

// ************************************************************************* //
