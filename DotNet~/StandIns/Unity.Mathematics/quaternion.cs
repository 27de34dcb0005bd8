// Mirrors Unity.Mathematics src/Unity.Mathematics/quaternion.cs (members used by the package only).
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A quaternion stored as a float4 (x, y, z, w); stand-in for Unity.Mathematics.quaternion.</summary>
    [Serializable]
    public partial struct quaternion : IEquatable<quaternion>, IFormattable
    {
        /// <summary>The quaternion components as (x, y, z, w).</summary>
        public float4 value;

        /// <summary>The identity rotation (0, 0, 0, 1).</summary>
        public static readonly quaternion identity = new quaternion(0.0f, 0.0f, 0.0f, 1.0f);

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public quaternion(float x, float y, float z, float w)
        {
            value.x = x;
            value.y = y;
            value.z = z;
            value.w = w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public quaternion(float4 value)
        {
            this.value = value;
        }

        /// <summary>Rotation of angle radians about a unit axis: (axis * sin(angle/2), cos(angle/2)).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static quaternion AxisAngle(float3 axis, float angle)
        {
            float sina, cosa;
            math.sincos(0.5f * angle, out sina, out cosa);
            return new quaternion(new float4(axis * sina, cosa));
        }

        /// <summary>Rotation from Euler angles (radians) applied in the given extrinsic order (default ZXY).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static quaternion Euler(float3 xyz, math.RotationOrder order = math.RotationOrder.ZXY)
        {
            // Each order of the real EulerXYZ..EulerZYX is the same product
            //   float4(s.xyz, c.x) * c.yxxy * c.zzyz + s.yxxy * s.zzyz * float4(c.xyz, s.x) * signs
            // with its own sign vector.
            switch (order)
            {
                case math.RotationOrder.XYZ: return EulerWithSigns(xyz, -1.0f, 1.0f, -1.0f, 1.0f);
                case math.RotationOrder.XZY: return EulerWithSigns(xyz, 1.0f, 1.0f, -1.0f, -1.0f);
                case math.RotationOrder.YXZ: return EulerWithSigns(xyz, -1.0f, 1.0f, 1.0f, -1.0f);
                case math.RotationOrder.YZX: return EulerWithSigns(xyz, -1.0f, -1.0f, 1.0f, 1.0f);
                case math.RotationOrder.ZXY: return EulerWithSigns(xyz, 1.0f, -1.0f, -1.0f, 1.0f);
                case math.RotationOrder.ZYX: return EulerWithSigns(xyz, 1.0f, -1.0f, 1.0f, -1.0f);
                default: return identity;
            }
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static quaternion EulerWithSigns(float3 xyz, float sx, float sy, float sz, float sw)
        {
            float3 h = 0.5f * xyz;
            float3 s = new float3(math.sin(h.x), math.sin(h.y), math.sin(h.z));
            float3 c = new float3(math.cos(h.x), math.cos(h.y), math.cos(h.z));
            return new quaternion(
                s.x * c.y * c.z + s.y * s.z * c.x * sx,
                s.y * c.x * c.z + s.x * s.z * c.y * sy,
                s.z * c.x * c.y + s.x * s.y * c.z * sz,
                c.x * c.y * c.z + s.y * s.z * s.x * sw);
        }

        /// <summary>
        /// Rotation whose forward (z) is forward and whose up lies in the forward/up plane. Falls back to identity
        /// when the inputs are degenerate (squared lengths outside (1e-35, 1e35) or not finite), as the real one.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static quaternion LookRotationSafe(float3 forward, float3 up)
        {
            float forwardLengthSq = math.dot(forward, forward);
            float upLengthSq = math.dot(up, up);

            forward *= math.rsqrt(forwardLengthSq);
            up *= math.rsqrt(upLengthSq);

            float3 t = math.cross(up, forward);
            float tLengthSq = math.dot(t, t);
            t *= math.rsqrt(tLengthSq);

            float mn = math.min(math.min(forwardLengthSq, upLengthSq), tLengthSq);
            float mx = math.max(math.max(forwardLengthSq, upLengthSq), tLengthSq);

            bool accept = mn > 1e-35f && mx < 1e35f && math.isfinite(forwardLengthSq) && math.isfinite(upLengthSq) && math.isfinite(tLengthSq);
            // The real one evaluates the rotation-matrix conversion unconditionally and then selects.
            float4 rotation = FromRotationColumns(t, math.cross(forward, t), forward);
            return new quaternion(math.select(new float4(0.0f, 0.0f, 0.0f, 1.0f), rotation, accept));
        }

        // The real quaternion(float3x3) constructor (columns u, v, w), written out component by component:
        // the same additions, the same sign flips (by xor of the sign bit) and the same branch-free
        // component reorderings, followed by normalize(float4).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static float4 FromRotationColumns(float3 u, float3 v, float3 w)
        {
            const uint S = 0x80000000u;

            uint uSign = math.asuint(u.x) & S;
            float t = v.y + math.asfloat(math.asuint(w.z) ^ uSign);
            bool uNegative = uSign != 0;
            bool tNegative = math.asint(t) < 0;
            float tr = 1.0f + math.abs(u.x);

            // sign_flips = (0,S,S,S) ^ (uMask & (0,S,0,S)) ^ (tMask & (S,S,S,0))
            uint fx = (tNegative ? S : 0u);
            uint fy = S ^ (uNegative ? S : 0u) ^ (tNegative ? S : 0u);
            uint fz = S ^ (tNegative ? S : 0u);
            uint fw = S ^ (uNegative ? S : 0u);

            float4 q = new float4(
                tr + math.asfloat(math.asuint(t) ^ fx),
                u.y + math.asfloat(math.asuint(v.x) ^ fy),
                w.x + math.asfloat(math.asuint(u.z) ^ fz),
                v.z + math.asfloat(math.asuint(w.y) ^ fw));

            // uMask set: take q.zwxy.
            if (uNegative)
                q = new float4(q.z, q.w, q.x, q.y);
            // tMask clear: take q.wzyx.
            if (!tNegative)
                q = new float4(q.w, q.z, q.y, q.x);

            return math.normalize(q);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(quaternion x)
        {
            return value.x == x.value.x && value.y == x.value.y && value.z == x.value.z && value.w == x.value.w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object x) { return x is quaternion other && Equals(other); }

        // Real: math.hash(q) = math.hash(q.value).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(value); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("quaternion({0}f, {1}f, {2}f, {3}f)", value.x, value.y, value.z, value.w);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("quaternion({0}f, {1}f, {2}f, {3}f)",
                value.x.ToString(format, formatProvider), value.y.ToString(format, formatProvider),
                value.z.ToString(format, formatProvider), value.w.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static quaternion quaternion(float x, float y, float z, float w) { return new quaternion(x, y, z, w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static quaternion quaternion(float4 value) { return new quaternion(value); }

        /// <summary>
        /// Inverse: the conjugate scaled by 1 / dot(q, q), as the real one computes it: rcp(dot) times each component,
        /// then times the sign vector (-1, -1, -1, 1) (a multiplication, not a negation: the two differ for NaN).
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static quaternion inverse(quaternion q)
        {
            float4 x = q.value;
            float r = 1.0f / dot(x, x);
            return new quaternion((r * x.x) * -1.0f, (r * x.y) * -1.0f, (r * x.z) * -1.0f, (r * x.w) * 1.0f);
        }

        /// <summary>
        /// Hamilton product a * b (apply b, then a), with the real one's operations in its order:
        /// a.wwww * b + (a.xyzx * b.wwwx + a.yzxy * b.zxyy) * (1, 1, 1, -1) - a.zxyz * b.yzxz.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static quaternion mul(quaternion a, quaternion b)
        {
            float4 p = a.value;
            float4 q = b.value;
            return new quaternion(
                p.w * q.x + (p.x * q.w + p.y * q.z) * 1.0f - p.z * q.y,
                p.w * q.y + (p.y * q.w + p.z * q.x) * 1.0f - p.x * q.z,
                p.w * q.z + (p.z * q.w + p.x * q.y) * 1.0f - p.y * q.x,
                p.w * q.w + (p.x * q.x + p.y * q.y) * -1.0f - p.z * q.z);
        }

        /// <summary>Rotates v by q: t = 2 * cross(q.xyz, v); v + q.w * t + cross(q.xyz, t).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 mul(quaternion q, float3 v)
        {
            float3 u = q.value.xyz;
            float3 t = 2.0f * cross(u, v);
            return v + q.value.w * t + cross(u, t);
        }

        /// <summary>Rotates v by q (same definition as mul(quaternion, float3)).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 rotate(quaternion q, float3 v)
        {
            float3 u = q.value.xyz;
            float3 t = 2.0f * cross(u, v);
            return v + q.value.w * t + cross(u, t);
        }
    }
}
