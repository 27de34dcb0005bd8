// Triangulates one checked planar region again from its boundary loops, without its interior points and its
// dropped straight-run points, for PlanarRegionMerger.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>A region's new triangles: the report's fan kept around its one interior point where that point sees
    /// every edge, else <see cref="CapTriangulator"/>'s ear clipping without fans; checked (counts, no fold, every
    /// edge once each way against the boundary) before they are appended.</summary>
    internal static unsafe class PlanarRegionTriangulator
    {
        // Triangulates a valid region's boundary (without its dropped points) again and appends the triangles to
        // s.Interior: a fan from its one interior point where that point sees every edge, else ear clipping.
        // False, with nothing appended, when a check fails.
        public static bool Retriangulate(float3* p, in PlanarRegion region, bool hasDropped, ref PlanarMergeScratch s)
        {
            int* next = s.Next.GetUnsafePtr();
            int* local = s.Local.GetUnsafePtr();
            byte* flags = s.Flags.GetUnsafePtr();
            ref var cap = ref s.Cap;

            // Local ids for the points kept, and the edges between them.
            s.Kept.Clear();
            for (int i = 0; i < region.BoundaryCount; i++)
            {
                int v = s.Boundary[region.BoundaryStart + i];
                if ((flags[v] & 2) != 0)
                    continue;
                local[v] = s.Kept.Length;
                s.Kept.Add(v);
            }
            int kept = s.Kept.Length;
            if (kept < 3)
                return false;
            cap.EdgeFrom.Clear();
            cap.EdgeTo.Clear();
            s.Skips.Clear();
            for (int i = 0; i < kept; i++)
            {
                int v = s.Kept[i];
                int w = next[v];
                for (int guard = region.BoundaryCount; (flags[w] & 2) != 0 && guard > 0; guard--)
                    w = next[w];
                if ((flags[w] & 2) != 0)
                    return false;
                cap.EdgeFrom.Add(i);
                cap.EdgeTo.Add(local[w]);
                s.Skips.Add((byte)(w != next[v] ? 1 : 0));
            }

            s.Points2.ResizeUninitialized(kept + 1);
            s.Positions.ResizeUninitialized(kept + 1);
            for (int i = 0; i <= kept; i++)
            {
                int v = i < kept ? s.Kept[i] : region.InteriorVertex;
                if (v < 0)
                {
                    s.Points2[i] = default;
                    s.Positions[i] = default;
                    continue;
                }
                float3 q = p[v];
                double dx = (double)q.x - region.OriginX, dy = (double)q.y - region.OriginY, dz = (double)q.z - region.OriginZ;
                s.Points2[i] = new float2((float)(dx * region.Ux + dy * region.Uy + dz * region.Uz),
                    (float)(dx * region.Vx + dy * region.Vy + dz * region.Vz));
                s.Positions[i] = q;
            }
            float2* q2 = s.Points2.GetUnsafePtr();

            int openChains = CapLoopBuilder.Build(kept, q2, ref cap);
            if (openChains != 0)
                return false;
            int looped = 0;
            for (int l = 0; l < cap.LoopRanges.Length; l++)
                looped += cap.LoopRanges[l].y;
            if (looped != kept)
                return false;
            int holes = cap.LoopRanges.Length - 1;

            s.Triangles.Clear();
            int centre = -1;
            if (region.InteriorCount == 1 && holes == 0 && CapFan.CentreSeesEdges(q2, kept, cap.EdgeFrom.GetUnsafePtr(), cap.EdgeTo.GetUnsafePtr()))
            {
                // The report's fan, kept around its own centre.
                centre = kept;
                for (int i = 0; i < kept; i++)
                    s.Triangles.Add(new int3(kept, cap.EdgeFrom[i], cap.EdgeTo[i]));
            }
            else
            {
                var counts = CapTriangulator.Triangulate(ref cap, ref s.Positions, ref s.Points2, s.Triangles,
                    (float)region.Extent, false, out bool inverted);
                if (inverted || counts.Uncapped != 0 || counts.Outer != 1 || counts.Fans != 0 || counts.Holes != holes ||
                    s.Triangles.Length != kept + 2 * holes - 2)
                    return false;
            }
            int oldCount = region.OrderEnd - region.OrderStart;
            if (!hasDropped && s.Triangles.Length >= oldCount)
                return false;

            // No folded triangle, and the new triangles with the boundary reversed close up: every edge once each way.
            double fold = -1e-6 * region.Extent * region.Extent;
            int newCount = s.Triangles.Length;
            s.EdgeKeys.Clear();
            for (int i = 0; i < newCount; i++)
            {
                int3 n = s.Triangles[i];
                if (n.x == n.y || n.y == n.z || n.z == n.x)
                    return false;
                if (PolygonMath.Orient(q2[n.x], q2[n.y], q2[n.z]) < fold)
                    return false;
                s.EdgeKeys.Add(PolygonMath.EdgeKey(n.x, n.y));
                s.EdgeKeys.Add(PolygonMath.EdgeKey(n.y, n.z));
                s.EdgeKeys.Add(PolygonMath.EdgeKey(n.z, n.x));
            }
            for (int i = 0; i < kept; i++)
                s.EdgeKeys.Add(PolygonMath.EdgeKey(cap.EdgeTo[i], cap.EdgeFrom[i]));
            KeySorter.Sort(s.EdgeKeys, s.Cap.SortTemp, s.Cap.SortCounts);
            int keyCount = s.EdgeKeys.Length;
            ulong* keys = s.EdgeKeys.GetUnsafePtr();
            if (keyCount % 2 != 0)
                return false;
            for (int i = 0; i < keyCount; i += 2)
                if (keys[i] >> 1 != keys[i + 1] >> 1 || (keys[i] & 1ul) == (keys[i + 1] & 1ul) ||
                    (i + 2 < keyCount && keys[i + 2] >> 1 == keys[i] >> 1))
                    return false;

            for (int i = 0; i < newCount; i++)
            {
                int3 n = s.Triangles[i];
                int a = n.x == centre ? region.InteriorVertex : s.Kept[n.x];
                int b = n.y == centre ? region.InteriorVertex : s.Kept[n.y];
                int c = n.z == centre ? region.InteriorVertex : s.Kept[n.z];
                s.NewIndices.Add(a);
                s.NewIndices.Add(b);
                s.NewIndices.Add(c);
                // Edges that did not exist before: diagonals, and boundary edges spanning dropped points.
                if (IsNewEdge(n.x, n.y, kept, ref s)) s.CheckEdges.Add(new int2(a, b));
                if (IsNewEdge(n.y, n.z, kept, ref s)) s.CheckEdges.Add(new int2(b, c));
                if (IsNewEdge(n.z, n.x, kept, ref s)) s.CheckEdges.Add(new int2(c, a));
            }
            return true;
        }

        // Whether the edge between local points x and y of a re-triangulated region is new: not a boundary edge
        // of the region as it was (local point i's boundary edge runs to cap.EdgeTo[i]).
        static bool IsNewEdge(int x, int y, int kept, ref PlanarMergeScratch s)
        {
            if (x < kept && s.Cap.EdgeTo[x] == y)
                return s.Skips[x] != 0;
            if (y < kept && s.Cap.EdgeTo[y] == x)
                return s.Skips[y] != 0;
            return true;
        }
    }
}
