// Working memory of the Voronoi local kernel (VoronoiLocalCut): the cell's polytope, the clipped surface's points and
// sections, and the caps'.
using System;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>Buffers <see cref="VoronoiLocalCut"/> and <see cref="VoronoiPolytope"/> work in, reused from one cell to
    /// the next of the same chain, so a warm fracture allocates nothing.</summary>
    internal struct VoronoiLocalScratch : IDisposable
    {
        /// <summary>The cell's planes (unit normal, offset) and the sign of the side kept (the cell's).</summary>
        public NativeList<float4> Planes;
        public NativeList<float> Keep;
        /// <summary>The polytope: vertex positions; faces as (first corner in <see cref="FaceVerts"/>, corner count,
        /// plane: a bisector's index in <see cref="Planes"/>, or -1 - b for face b of the starting box), corners in
        /// counter-clockwise order seen from outside; per corner, the face across its outgoing edge.</summary>
        public NativeList<float3> PolyPoints;
        public NativeList<int3> Faces;
        public NativeList<int> FaceVerts;
        public NativeList<int> FaceNeighbour;
        public NativeList<int3> NewFaces;
        public NativeList<int> NewFaceVerts;
        public NativeList<float> PointSide;
        public NativeList<int3> ClipEdges;
        public NativeList<int2> Section;
        /// <summary>Per polytope vertex: 1 inside the mesh, -1 outside, 0 not known yet.</summary>
        public NativeList<sbyte> Status;
        /// <summary>Per face: 1 when an open input's section chains on it do not close over its boundary.</summary>
        public NativeList<byte> FaceOpen;
        /// <summary>The bisector planes that are faces of the polytope.</summary>
        public NativeList<int> Active;
        /// <summary>The active planes with the kept side's sign folded in (positive inside the cell).</summary>
        public NativeList<float4> ActivePlanes;

        /// <summary>The clipped surface's points (input vertices, input edge x plane, triangle x two planes):
        /// position, attributes, output vertex (-1 until written), and for a triangle x two planes point the planes.</summary>
        public NativeList<float3> PointPos;
        public NativeList<float> PointAttr;
        public NativeList<int> PointOut;
        /// <summary>Per point: 1 for an input vertex's point whose vertex is <see cref="Vertex.Far"/>.</summary>
        public NativeList<byte> PointFar;
        public NativeList<int2> PointPlanes;
        public EdgeMap PointKeys;
        public NativeList<int> Crossing;
        public NativeList<int> Ring;
        public NativeList<int> RingTag;
        public NativeList<int> NewRing;
        public NativeList<int> NewRingTag;
        public NativeList<float> RingSide;
        /// <summary>Section segments (from, to, plane), in the cap's winding (against the surface's).</summary>
        public NativeList<int3> Sections;
        /// <summary>While the caps are built: where each plane's sections begin in <see cref="Sections"/> (grouped by
        /// plane), and the other buffer of the grouping.</summary>
        public NativeList<int> SectionStart;
        public NativeList<int3> SectionsByPlane;
        /// <summary>Triangle x two planes points kept: (point, plane a, plane b).</summary>
        public NativeList<int3> Triples;
        public NativeList<float> Temp;
        /// <summary>Per input vertex, valid where its stamp is <c>Stamp[0]</c> (this call's), in one record so a vertex
        /// is one memory access: <see cref="Vertex"/>. The stamp lives in native memory, so a job's copy of the
        /// workspace counts on from the last call of any copy.</summary>
        public NativeList<Vertex> Vertices;
        public NativeList<int> Stamp;
        /// <summary>The piece's triangles near the cell, ascending (<see cref="VoronoiTriangleGrid"/>), and one bit per
        /// triangle of the piece marking them while they are found (all zero between calls).</summary>
        public NativeList<int> Candidates;
        public NativeList<ulong> Marks;
        /// <summary>Exact-position slots joining section endpoints at one position (<see cref="ExactPositionTable"/>).</summary>
        public NativeList<int> Slots;

        public CapScratch Cap;
        public NativeList<float3> CapPositions;
        public NativeList<float2> CapPoints2;
        public NativeList<int3> CapTriangles;
        /// <summary>Per surface point and per polytope vertex: its cap point on the face being capped (-1 none), and
        /// its role among the face's sections (1 starts one, 2 ends one).</summary>
        public NativeList<int> PointLocal;
        public NativeList<byte> PointRole;
        public NativeList<int> CornerLocal;
        public NativeList<int> CapSource;
        /// <summary>A face's boundary walk: items (point, kind: 0 polytope vertex, 1 surface point) and their
        /// parameters along the edge.</summary>
        public NativeList<int2> Items;
        public NativeList<float> ItemT;
        public EdgeAnalysisScratch Edges;

        /// <summary>An input vertex's state in one call: its sides of the active planes (bit j of <see cref="In"/>:
        /// inside plane Active[j], of <see cref="Out"/>: outside), its surface point and its output vertex (-1 none
        /// yet), and the call's stamp when these are valid.</summary>
        public struct Vertex
        {
            /// <summary>Bit j: inside active plane j; else outside it (a vertex on a plane is not classified).</summary>
            public ulong In;
            public int Point;
            public int Output;
            public int Stamp;
            /// <summary>1 when the vertex is farther than <see cref="VoronoiLocalCut.FaceReach"/> inside every face
            /// plane (no point the kernel makes can be within the weld of it).</summary>
            public byte Far;
        }

        /// <summary>The output vertices at the positions of input vertices far from every face (<see cref="Vertex.Far"/>),
        /// all of them, whether copied for a kept triangle or a clipped one's corner: the snap leaves them out of its
        /// search (<see cref="PieceSnap.Snap(ref MeshBuffers, byte*, ref PieceSnapScratch)"/>) and the part labelling
        /// looks them up only where a part can meet them (<see cref="IslandLabeler.Label(in MeshBuffers, byte*, ref IslandScratch)"/>); and one byte per output
        /// vertex marking them.</summary>
        public NativeList<int> FarOutput;
        public NativeList<byte> FarMask;

        public VoronoiLocalScratch(AllocatorManager.AllocatorHandle allocator)
        {
            Planes = new NativeList<float4>(32, allocator);
            Keep = new NativeList<float>(32, allocator);
            PolyPoints = new NativeList<float3>(64, allocator);
            Faces = new NativeList<int3>(32, allocator);
            FaceVerts = new NativeList<int>(128, allocator);
            FaceNeighbour = new NativeList<int>(128, allocator);
            NewFaces = new NativeList<int3>(32, allocator);
            NewFaceVerts = new NativeList<int>(128, allocator);
            PointSide = new NativeList<float>(64, allocator);
            ClipEdges = new NativeList<int3>(32, allocator);
            Section = new NativeList<int2>(32, allocator);
            Status = new NativeList<sbyte>(64, allocator);
            FaceOpen = new NativeList<byte>(32, allocator);
            Active = new NativeList<int>(32, allocator);
            ActivePlanes = new NativeList<float4>(32, allocator);
            PointPos = new NativeList<float3>(256, allocator);
            PointAttr = new NativeList<float>(256, allocator);
            PointOut = new NativeList<int>(256, allocator);
            PointFar = new NativeList<byte>(256, allocator);
            PointPlanes = new NativeList<int2>(256, allocator);
            PointKeys = new EdgeMap(256, allocator);
            Crossing = new NativeList<int>(32, allocator);
            Ring = new NativeList<int>(32, allocator);
            RingTag = new NativeList<int>(32, allocator);
            NewRing = new NativeList<int>(32, allocator);
            NewRingTag = new NativeList<int>(32, allocator);
            RingSide = new NativeList<float>(32, allocator);
            Sections = new NativeList<int3>(256, allocator);
            SectionStart = new NativeList<int>(64, allocator);
            SectionsByPlane = new NativeList<int3>(256, allocator);
            Triples = new NativeList<int3>(64, allocator);
            Temp = new NativeList<float>(16, allocator);
            Vertices = new NativeList<Vertex>(256, allocator);
            Stamp = new NativeList<int>(1, allocator);
            Stamp.Add(0);
            Candidates = new NativeList<int>(256, allocator);
            FarOutput = new NativeList<int>(256, allocator);
            FarMask = new NativeList<byte>(256, allocator);
            Marks = new NativeList<ulong>(64, allocator);
            Slots = new NativeList<int>(64, allocator);
            Cap = new CapScratch(allocator);
            CapPositions = new NativeList<float3>(64, allocator);
            CapPoints2 = new NativeList<float2>(64, allocator);
            CapTriangles = new NativeList<int3>(64, allocator);
            PointLocal = new NativeList<int>(256, allocator);
            PointRole = new NativeList<byte>(256, allocator);
            CornerLocal = new NativeList<int>(64, allocator);
            CapSource = new NativeList<int>(64, allocator);
            Items = new NativeList<int2>(32, allocator);
            ItemT = new NativeList<float>(32, allocator);
            Edges = new EdgeAnalysisScratch(allocator);
        }

        public void Dispose()
        {
            Planes.Dispose();
            Keep.Dispose();
            PolyPoints.Dispose();
            Faces.Dispose();
            FaceVerts.Dispose();
            FaceNeighbour.Dispose();
            NewFaces.Dispose();
            NewFaceVerts.Dispose();
            PointSide.Dispose();
            ClipEdges.Dispose();
            Section.Dispose();
            Status.Dispose();
            FaceOpen.Dispose();
            Active.Dispose();
            ActivePlanes.Dispose();
            PointPos.Dispose();
            PointAttr.Dispose();
            PointOut.Dispose();
            PointFar.Dispose();
            PointPlanes.Dispose();
            PointKeys.Dispose();
            Crossing.Dispose();
            Ring.Dispose();
            RingTag.Dispose();
            NewRing.Dispose();
            NewRingTag.Dispose();
            RingSide.Dispose();
            Sections.Dispose();
            SectionStart.Dispose();
            SectionsByPlane.Dispose();
            Triples.Dispose();
            Temp.Dispose();
            Vertices.Dispose();
            Stamp.Dispose();
            Candidates.Dispose();
            FarOutput.Dispose();
            FarMask.Dispose();
            Marks.Dispose();
            Slots.Dispose();
            Cap.Dispose();
            CapPositions.Dispose();
            CapPoints2.Dispose();
            CapTriangles.Dispose();
            PointLocal.Dispose();
            PointRole.Dispose();
            CornerLocal.Dispose();
            CapSource.Dispose();
            Items.Dispose();
            ItemT.Dispose();
            Edges.Dispose();
        }
    }
}
