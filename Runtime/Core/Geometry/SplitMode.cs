// How a triangle that straddles the cutting plane is split.
namespace RealtimeDestruction.Core
{
    /// <summary>How <see cref="PlaneCut"/> splits a triangle with one vertex on one side and two on the other.</summary>
    public enum SplitMode
    {
        /// <summary>The report's split: one triangle on the lone vertex's side, three on the other fanned
        /// around the midpoint of the edge between the two vertices there; the triangle across that edge is
        /// split at the same midpoint so no T-junction remains.</summary>
        FourWay = 0,
        /// <summary>The plain split: one triangle and a quad cut along its shorter diagonal.</summary>
        ThreeWay = 1,
    }
}
