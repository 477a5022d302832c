#include "prescribedMotion.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace bodyMotions
{
    defineTypeNameAndDebug(prescribed, 0);
    addToRunTimeSelectionTable(bodyMotion, prescribed, dictionary);
}
}


Foam::bodyMotions::prescribed::prescribed(const dictionary& dict)
:
    bodyMotion(dict),
    displacement_(Function1<scalar>::New("displacement", dict))
{}


Foam::scalar Foam::bodyMotions::prescribed::predictAcceleration
(
    const state& st,
    const scalar t,
    const scalar dt
) const
{
    // Velocity at the end of the step by a central difference
    const scalar t1 = t + dt;
    const scalar h = 0.5*dt;
    const scalar U1 =
        (displacement_->value(t1 + h) - displacement_->value(t1 - h))/(2*h);
    return (U1 - st.U)/dt;
}


void Foam::bodyMotions::prescribed::advance
(
    state& st,
    const scalar t,
    const scalar dt,
    const scalar,
    const vector&,
    const fluidForce&
) const
{
    st.a = predictAcceleration(st, t, dt);
    st.U += st.a*dt;
    st.s = displacement_->value(t + dt);
}

// ************************************************************************* //
