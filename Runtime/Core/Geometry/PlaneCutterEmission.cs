// PlaneCutter pass 3: the cap, and both sides' triangles emitted with the four-way (or three-way) split.
using System.Runtime.CompilerServices;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    internal unsafe partial struct PlaneCutter
    {
        // ---- The cap ------------------------------------------------------------------------------------

        void BuildCap(ref CutResult result)
        {
            int pointCount = m_Scratch.CapPoints.Count;
            m_Scratch.CapPosition.ResizeUninitialized(pointCount);
            m_Scratch.CapPoint2.ResizeUninitialized(pointCount);
            for (int i = 0; i < pointCount; i++)
            {
                float3 p = m_Scratch.CapPoints[i];
                m_Scratch.CapPosition[i] = p;
                m_Scratch.CapPoint2[i] = new float2(math.dot(p, m_AxisU), math.dot(p, m_AxisV));
            }

            // The cap runs against the negative side's boundary.
            ref var cap = ref m_Scratch.Cap;
            cap.EdgeFrom.Clear();
            cap.EdgeTo.Clear();
            for (int i = 0; i < m_Scratch.BoundaryEdges.Length; i++)
            {
                int3 e = m_Scratch.BoundaryEdges[i];
                int from = e.z > 0 ? e.y : e.x;
                int to = e.z > 0 ? e.x : e.y;
                for (int k = math.abs(e.z); k > 0; k--)
                {
                    cap.EdgeFrom.Add(from);
                    cap.EdgeTo.Add(to);
                }
            }
            result.OpenChainCount = CapLoopBuilder.Build(pointCount, m_Scratch.CapPoint2.GetUnsafePtr(), ref cap);
            m_Scratch.CapTriangles.Clear();
            var counts = CapTriangulator.Triangulate(ref cap, ref m_Scratch.CapPosition, ref m_Scratch.CapPoint2,
                m_Scratch.CapTriangles, m_Scale, out bool inverted);
            m_CapNormalSign = inverted ? -1f : 1f;
            result.CapLoopCount = counts.Outer;
            result.CapHoleCount = counts.Holes;
            result.FanCapCount = counts.Fans;
            result.UncappedLoopCount = counts.Uncapped;
            result.CapTriangleCount = m_Scratch.CapTriangles.Length;
        }

        // ---- Pass 3: emission ---------------------------------------------------------------------------

        void Emit(ref CutResult result)
        {
            int n = m_VertexCount;
            m_Scratch.RemapPositive.ResizeUninitialized(n);
            m_Scratch.RemapNegative.ResizeUninitialized(n);
            UnsafeUtility.MemSet(m_Scratch.RemapPositive.GetUnsafePtr(), 0xFF, (long)n * sizeof(int));
            UnsafeUtility.MemSet(m_Scratch.RemapNegative.GetUnsafePtr(), 0xFF, (long)n * sizeof(int));
            int cutCount = m_Scratch.CutPosition.Length;
            m_Scratch.CutOutPositive.ResizeUninitialized(cutCount);
            m_Scratch.CutOutNegative.ResizeUninitialized(cutCount);
            UnsafeUtility.MemSet(m_Scratch.CutOutPositive.GetUnsafePtr(), 0xFF, (long)cutCount * sizeof(int));
            UnsafeUtility.MemSet(m_Scratch.CutOutNegative.GetUnsafePtr(), 0xFF, (long)cutCount * sizeof(int));
            int capCount = m_Scratch.CapPosition.Length;
            m_Scratch.CapOutPositive.ResizeUninitialized(capCount);
            m_Scratch.CapOutNegative.ResizeUninitialized(capCount);
            UnsafeUtility.MemSet(m_Scratch.CapOutPositive.GetUnsafePtr(), 0xFF, (long)capCount * sizeof(int));
            UnsafeUtility.MemSet(m_Scratch.CapOutNegative.GetUnsafePtr(), 0xFF, (long)capCount * sizeof(int));
            m_Scratch.MidOutPositive.Reset(m_Scratch.MidEdges.Count * 2 + 16);
            m_Scratch.MidOutNegative.Reset(m_Scratch.MidEdges.Count * 2 + 16);
            if (m_HasMidEdges)
                FindMidEndpoints(n);
            m_PositiveRemap = m_Scratch.RemapPositive.GetUnsafePtr();
            m_NegativeRemap = m_Scratch.RemapNegative.GetUnsafePtr();
            int triangles = m_Input.IndexCount / 3;
            int extraVertices = 4 * result.SplitTriangleCount + 16;
            m_PositiveWriter.Begin(m_Positive, n / 2 + extraVertices, 3 * (triangles / 2 + 4 * result.SplitTriangleCount) + 48);
            m_NegativeWriter.Begin(m_Negative, n / 2 + extraVertices, 3 * (triangles / 2 + 4 * result.SplitTriangleCount) + 48);

            int straddle = 0;
            int interior = m_Options.InteriorSubMesh;
            for (int s = 0; s < m_Input.SubMeshCount; s++)
            {
                SubMeshRange range = m_Input.SubMeshes[s];
                int first = range.IndexStart / 3, end = first + range.IndexCount / 3;
                if (s == interior)
                {
                    m_Scratch.LeadingVertexCounts[0] = m_PositiveWriter.VertexCount;
                    m_Scratch.LeadingVertexCounts[1] = m_NegativeWriter.VertexCount;
                }
                for (int t = first; t < end; t++)
                {
                    byte cls = m_Class[t];
                    if (cls == k_Skip)
                        continue;
                    int a = m_Indices[3 * t], b = m_Indices[3 * t + 1], c = m_Indices[3 * t + 2];
                    if (cls == k_Straddle)
                        EmitStraddle(a, b, c, m_Scratch.StraddleCuts[straddle++]);
                    else if (!(m_HasMidEdges && HasTwoMidEndpoints(a, b, c) && EmitMidpointSplit(cls == k_Positive ? 1 : -1, a, b, c)))
                    {
                        if (cls == k_Positive)
                            EmitWhole(ref m_PositiveWriter, m_PositiveRemap, a, b, c);
                        else
                            EmitWhole(ref m_NegativeWriter, m_NegativeRemap, a, b, c);
                    }
                }
                if (s == interior)
                    EmitCaps();
                m_PositiveWriter.CloseSubMesh();
                m_NegativeWriter.CloseSubMesh();
            }
            if (interior < 0)
            {
                EmitCaps();
                m_PositiveWriter.CloseSubMesh();
                m_NegativeWriter.CloseSubMesh();
            }
            m_PositiveWriter.End();
            m_NegativeWriter.End();
        }

        // A whole triangle (no midpoint on its edges) into one side's output, its corners numbered there in the
        // order they are first used, as Out does.
        void EmitWhole(ref OutputWriter writer, int* remap, int a, int b, int c)
        {
            int ra = OutTo(ref writer, remap, a);
            int rb = OutTo(ref writer, remap, b);
            int rc = OutTo(ref writer, remap, c);
            writer.AddTriangle(ra, rb, rc);
        }

        // A whole triangle whose neighbour across an edge was split at that edge's midpoint: split here too,
        // fanning the triangle (now a polygon with the midpoints on its edges) from one midpoint. False, having
        // emitted nothing, when no edge of the triangle is a midpoint edge (the caller has checked that two corners are
        // midpoint edge endpoints, HasTwoMidEndpoints).
        [MethodImpl(MethodImplOptions.NoInlining)]
        bool EmitMidpointSplit(int side, int a, int b, int c)
        {
            int mab = MidIfSplit(side, a, b), mbc = MidIfSplit(side, b, c), mca = MidIfSplit(side, c, a);
            if (mab < 0 && mbc < 0 && mca < 0)
                return false;
            var ring = new Ring();
            ring.Add(Out(side, a));
            int firstMid = -1;
            if (mab >= 0) { firstMid = ring.Count; ring.Add(mab); }
            ring.Add(Out(side, b));
            if (mbc >= 0) { if (firstMid < 0) firstMid = ring.Count; ring.Add(mbc); }
            ring.Add(Out(side, c));
            if (mca >= 0) { if (firstMid < 0) firstMid = ring.Count; ring.Add(mca); }
            int count = ring.Count;
            for (int i = 1; i + 1 < count; i++)
                AddTriangle(side, ring[firstMid], ring[(firstMid + i) % count], ring[(firstMid + i + 1) % count]);
            m_MidSplits++;
            return true;
        }

        [MethodImpl(MethodImplOptions.NoInlining)]
        void EmitStraddle(int a, int b, int c, int3 cuts)
        {
            for (int side = -1; side <= 1; side += 2)
            {
                var ring = new Ring();
                BuildRing(a, b, c, cuts, side, ref ring);
                if (ring.Count == 3)
                {
                    AddTriangle(side, RefOut(side, ring[0]), RefOut(side, ring[1]), RefOut(side, ring[2]));
                    continue;
                }
                // Four corners: the two input vertices on this side are adjacent in the ring.
                int k = 0;
                while (!(ring[k] >= 0 && ring[(k + 1) & 3] >= 0))
                    k++;
                int o0 = RefOut(side, ring[k]), o1 = RefOut(side, ring[(k + 1) & 3]);
                int o2 = RefOut(side, ring[(k + 2) & 3]), o3 = RefOut(side, ring[(k + 3) & 3]);
                if (m_Options.Split == SplitMode.FourWay)
                {
                    int m = MidVertex(side, ring[k], ring[(k + 1) & 3]);
                    AddTriangle(side, m, o1, o2);
                    AddTriangle(side, m, o2, o3);
                    AddTriangle(side, m, o3, o0);
                }
                else
                {
                    float3 q0 = OutPosition(side, o0), q1 = OutPosition(side, o1);
                    float3 q2 = OutPosition(side, o2), q3 = OutPosition(side, o3);
                    if (math.distancesq(q0, q2) <= math.distancesq(q1, q3))
                    {
                        AddTriangle(side, o0, o1, o2);
                        AddTriangle(side, o0, o2, o3);
                    }
                    else
                    {
                        AddTriangle(side, o1, o2, o3);
                        AddTriangle(side, o1, o3, o0);
                    }
                }
            }
        }

        void EmitCaps()
        {
            int count = m_Scratch.CapTriangles.Length;
            for (int i = 0; i < count; i++)
            {
                int3 t = m_Scratch.CapTriangles[i];
                AddTriangle(-1, CapOut(-1, t.x), CapOut(-1, t.y), CapOut(-1, t.z));
                AddTriangle(1, CapOut(1, t.x), CapOut(1, t.z), CapOut(1, t.y));
            }
        }

        void AddTriangle(int side, int a, int b, int c)
        {
            if (side > 0)
                m_PositiveWriter.AddTriangle(a, b, c);
            else
                m_NegativeWriter.AddTriangle(a, b, c);
        }

        int AddVertex(int side, float3 position, float* attributes)
        {
            return side > 0 ? m_PositiveWriter.AddVertex(position, attributes) : m_NegativeWriter.AddVertex(position, attributes);
        }

        float3 OutPosition(int side, int vertex) => side > 0 ? m_PositiveWriter.Position(vertex) : m_NegativeWriter.Position(vertex);

        int Out(int side, int v) => side > 0
            ? OutTo(ref m_PositiveWriter, m_PositiveRemap, v)
            : OutTo(ref m_NegativeWriter, m_NegativeRemap, v);

        // Input vertex v's number in one side's output (writer and remap), added there on its first use.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        int OutTo(ref OutputWriter writer, int* remap, int v)
        {
            KernelChecks.Index(v, m_VertexCount);
            int r = remap[v];
            if (r < 0)
            {
                r = writer.AddVertex(m_Positions[v], m_Attributes + (long)v * m_Stride);
                remap[v] = r;
            }
            return r;
        }

        int RefOut(int side, int reference)
        {
            if (reference >= 0)
                return Out(side, reference);
            int cut = -1 - reference;
            int* remap = side > 0 ? m_Scratch.CutOutPositive.GetUnsafePtr() : m_Scratch.CutOutNegative.GetUnsafePtr();
            int r = remap[cut];
            if (r < 0)
            {
                r = AddVertex(side, m_Scratch.CutPosition[cut], m_Scratch.CutAttributes.GetUnsafePtr() + (long)cut * m_Stride);
                remap[cut] = r;
            }
            return r;
        }

        // Every vertex's midpoint-edge endpoint key, and a byte per vertex saying whether it has one (the key
        // is written only then), so the whole triangles far from the plane are ruled out by reading three bytes.
        // Endpoints of midpoint edges belong to crossing triangles, so they lie in a thin slab around the plane
        // and in the box of those triangles, and their distances pass the filter (MayBeMidEndpoint): most
        // vertices are ruled out without a lookup.
        void FindMidEndpoints(int n)
        {
            m_Scratch.VertexMidKey.ResizeUninitialized(n);
            m_Scratch.VertexIsMidEndpoint.ResizeUninitialized(n);
            int* keys = m_Scratch.VertexMidKey.GetUnsafePtr();
            byte* isEndpoint = m_Scratch.VertexIsMidEndpoint.GetUnsafePtr();
            m_MidKeys = keys;
            m_MidFlags = isEndpoint;
            float maxDistance = m_MidMaxDistance;
            float3 min = m_MidMin, max = m_MidMax;
            for (int i = 0; i < n; i++)
            {
                KernelChecks.Index(i, m_Scratch.VertexMidKey.Length);
                KernelChecks.Index(i, m_Scratch.VertexIsMidEndpoint.Length);
                byte found = 0;
                float d = m_Distance[i];
                if (math.abs(d) <= maxDistance && MayBeMidEndpoint(d))
                {
                    float3 p = m_Positions[i];
                    if (math.all(p >= min) && math.all(p <= max))
                    {
                        int k = m_Scratch.MidEndpoints.Find(p);
                        if (k >= 0)
                        {
                            keys[i] = k;
                            found = 1;
                        }
                    }
                }
                isEndpoint[i] = found;
            }
        }

        // The midpoint-edge endpoint key of vertex v, or -1.
        int MidKey(int v)
        {
            KernelChecks.Index(v, m_VertexCount);
            return m_MidFlags[v] != 0 ? m_MidKeys[v] : -1;
        }

        // A triangle can only touch a midpoint edge with two of its corners on midpoint edge endpoints.
        bool HasTwoMidEndpoints(int a, int b, int c)
        {
            KernelChecks.Index(a, m_VertexCount);
            KernelChecks.Index(b, m_VertexCount);
            KernelChecks.Index(c, m_VertexCount);
            return m_MidFlags[a] + m_MidFlags[b] + m_MidFlags[c] >= 2;
        }

        int MidIfSplit(int side, int u, int w)
        {
            int ku = MidKey(u);
            if (ku < 0)
                return -1;
            int kw = MidKey(w);
            if (kw < 0 || !m_Scratch.MidEdges.ContainsKey(EdgeMap.PairKey(ku, kw)))
                return -1;
            return MidVertex(side, u, w);
        }

        // The midpoint vertex of edge (u, w) on one side, made once per index pair. (a + b) / 2 is symmetric,
        // so the triangle across a UV seam gets the same position from its own pair.
        int MidVertex(int side, int u, int w)
        {
            ref var map = ref (side > 0 ? ref m_Scratch.MidOutPositive : ref m_Scratch.MidOutNegative);
            int next = side > 0 ? m_PositiveWriter.VertexCount : m_NegativeWriter.VertexCount;
            int index = map.GetOrAdd(EdgeMap.PairKey(u, w), next, out bool added);
            if (!added)
                return index;
            float3 position = (m_Positions[u] + m_Positions[w]) * 0.5f;
            m_Scratch.VertexTemp.ResizeUninitialized(math.max(1, m_Stride));
            float* temp = m_Scratch.VertexTemp.GetUnsafePtr();
            if (m_Stride > 0)
                VertexAttributes.Midpoint(m_Layout, m_Attributes + (long)u * m_Stride, m_Attributes + (long)w * m_Stride, temp);
            AddVertex(side, position, temp);
            return index;
        }

        int CapOut(int side, int point)
        {
            int* remap = side > 0 ? m_Scratch.CapOutPositive.GetUnsafePtr() : m_Scratch.CapOutNegative.GetUnsafePtr();
            int r = remap[point];
            if (r >= 0)
                return r;
            float3 position = m_Scratch.CapPosition[point];
            m_Scratch.VertexTemp.ResizeUninitialized(math.max(1, m_Stride));
            float* temp = m_Scratch.VertexTemp.GetUnsafePtr();
            if (m_Stride > 0)
            {
                // The negative piece's cap faces along the normal (for an outward-wound mesh).
                float3 normal = m_Normal * (side < 0 ? m_CapNormalSign : -m_CapNormalSign);
                float2 uv = new float2(math.dot(position, m_AxisU), math.dot(position, m_AxisV)) / m_Options.CapMetresPerUv
                            + m_Options.CapUvOffset;
                VertexAttributes.WriteCap(m_Layout, normal, m_AxisU, math.dot(normal, m_Normal) > 0f ? 1f : -1f,
                    m_Options.CapColor, uv, temp);
            }
            r = AddVertex(side, position, temp);
            remap[point] = r;
            return r;
        }
    }
}
