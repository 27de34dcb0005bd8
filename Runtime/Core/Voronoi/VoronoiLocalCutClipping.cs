// VoronoiLocalCut: one triangle clipped by the cell's face planes it crosses, with symbolic points made once.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    internal static unsafe partial class VoronoiLocalCut
    {
        static int NewPoint(float3 position, int2 planes, ref VoronoiLocalScratch s, int stride)
        {
            int id = s.PointPos.Length;
            s.PointPos.Add(position);
            s.PointOut.Add(-1);
            s.PointFar.Add(0);
            s.PointPlanes.Add(planes);
            s.PointAttr.ResizeUninitialized((id + 1) * stride);
            return id;
        }

        static int VertexPoint(in MeshSource mesh, int v, ref VoronoiLocalScratch s)
        {
            VoronoiLocalScratch.Vertex* vertex = s.Vertices.GetUnsafePtr() + v;
            int id = vertex->Point;
            if (id >= 0)
                return id;
            id = s.PointPos.Length;
            vertex->Point = id;
            int stride = mesh.Layout.Stride;
            NewPoint(mesh.Positions[v], new int2(-1, -1), ref s, stride);
            // A vertex a kept triangle wrote already has its output vertex.
            s.PointOut[id] = vertex->Output;
            s.PointFar[id] = vertex->Far;
            if (stride > 0)
                UnsafeUtility.MemCpy(s.PointAttr.GetUnsafePtr() + (long)id * stride, mesh.Attributes + (long)v * stride,
                    stride * sizeof(float));
            return id;
        }

        // The point where input edge (u, w) crosses plane k, made once per index pair and plane, from the endpoints in
        // position order (the plane cut's cut point formula), so every triangle on the edge gets the same bits.
        static int EdgePlanePoint(in MeshSource mesh, int u, int w, int k, ref VoronoiLocalScratch s)
        {
            uint lo = (uint)math.min(u, w), hi = (uint)math.max(u, w);
            ulong key = (1UL << 63) | ((ulong)lo << 35) | ((ulong)hi << 8) | (uint)k;
            int id = s.PointKeys.GetOrAdd(key, s.PointPos.Length, out bool added);
            if (!added)
                return id;
            float3 pu = mesh.Positions[u], pw = mesh.Positions[w];
            if (PositionLess(pw, pu))
            {
                int swap = u; u = w; w = swap;
                float3 sp = pu; pu = pw; pw = sp;
            }
            float4 plane = s.Planes[k];
            float du = math.dot(plane.xyz, pu) - plane.w, dw = math.dot(plane.xyz, pw) - plane.w;
            float t = du / (du - dw);
            int stride = mesh.Layout.Stride;
            NewPoint(pu + t * (pw - pu), new int2(-1, -1), ref s, stride);
            if (stride > 0)
                VertexAttributes.Lerp(mesh.Layout, mesh.Attributes + (long)u * stride, mesh.Attributes + (long)w * stride, t,
                    s.PointAttr.GetUnsafePtr() + (long)id * stride);
            return id;
        }

        // The point where the section segment (u, w) on plane `onPlane` crosses plane k: a point of the polytope edge
        // between the two faces, made by this triangle alone.
        static int TriplePoint(in MeshSource mesh, int u, int w, int onPlane, int k, ref VoronoiLocalScratch s)
        {
            float4 plane = s.Planes[k];
            float3 pu = s.PointPos[u], pw = s.PointPos[w];
            float du = math.dot(plane.xyz, pu) - plane.w, dw = math.dot(plane.xyz, pw) - plane.w;
            float t = du / (du - dw);
            int stride = mesh.Layout.Stride;
            int id = NewPoint(pu + t * (pw - pu), new int2(math.min(onPlane, k), math.max(onPlane, k)), ref s, stride);
            if (stride > 0)
            {
                float* attributes = s.PointAttr.GetUnsafePtr();
                VertexAttributes.Lerp(mesh.Layout, attributes + (long)u * stride, attributes + (long)w * stride, t,
                    attributes + (long)id * stride);
            }
            return id;
        }

        static bool PositionLess(float3 a, float3 b)
        {
            if (a.x != b.x) return a.x < b.x;
            if (a.y != b.y) return a.y < b.y;
            return a.z < b.z;
        }

        // Clips the ring (s.Ring, with per edge the input edge it lies on, -1 - e, or the plane it lies on) by plane k:
        // 1 when something is left, 0 when nothing, -1 when a point lies exactly on the plane.
        static int ClipRing(in MeshSource mesh, int a, int b, int c, int k, ref VoronoiLocalScratch s)
        {
            int n = s.Ring.Length;
            s.RingSide.ResizeUninitialized(n);
            bool anyOut = false, anyIn = false;
            for (int i = 0; i < n; i++)
            {
                float d = VoronoiPolytope.Inside(s, k, s.PointPos[s.Ring[i]]);
                if (d == 0f)
                    return -1;
                s.RingSide[i] = d;
                if (d < 0f)
                    anyOut = true;
                else
                    anyIn = true;
            }
            if (!anyOut)
                return 1;
            if (!anyIn)
                return 0;
            s.NewRing.Clear();
            s.NewRingTag.Clear();
            for (int i = 0; i < n; i++)
            {
                int next = i + 1 == n ? 0 : i + 1;
                int u = s.Ring[i], w = s.Ring[next], tag = s.RingTag[i];
                bool inU = s.RingSide[i] > 0f, inW = s.RingSide[next] > 0f;
                if (inU)
                {
                    s.NewRing.Add(u);
                    s.NewRingTag.Add(tag);
                }
                if (inU != inW)
                {
                    int x;
                    if (tag < 0)
                    {
                        int e = -1 - tag;
                        int from = e == 0 ? a : e == 1 ? b : c, to = e == 0 ? b : e == 1 ? c : a;
                        x = EdgePlanePoint(mesh, from, to, k, ref s);
                    }
                    else
                        x = TriplePoint(mesh, u, w, tag, k, ref s);
                    s.NewRing.Add(x);
                    s.NewRingTag.Add(inU ? k : tag);
                }
            }
            NativeList<int> ring = s.Ring;
            s.Ring = s.NewRing;
            s.NewRing = ring;
            NativeList<int> tags = s.RingTag;
            s.RingTag = s.NewRingTag;
            s.NewRingTag = tags;
            return s.Ring.Length >= 3 ? 1 : 0;
        }

        // The clipped triangle as a fan, its edges on planes as section segments (reversed: the cap runs against the
        // surface), and its triangle x two planes points.
        static void EmitRing(ref MeshBuffers output, ref VoronoiLocalScratch s)
        {
            int n = s.Ring.Length;
            int first = OutVertex(s.Ring[0], ref output, ref s);
            int previous = OutVertex(s.Ring[1], ref output, ref s);
            for (int i = 2; i < n; i++)
            {
                int current = OutVertex(s.Ring[i], ref output, ref s);
                AddTriangle(first, previous, current, ref output);
                previous = current;
            }
            for (int i = 0; i < n; i++)
            {
                int point = s.Ring[i];
                if (s.RingTag[i] >= 0)
                    s.Sections.Add(new int3(s.Ring[i + 1 == n ? 0 : i + 1], point, s.RingTag[i]));
                int2 planes = s.PointPlanes[point];
                if (planes.x >= 0)
                    s.Triples.Add(new int3(point, planes.x, planes.y));
            }
        }
    }
}
