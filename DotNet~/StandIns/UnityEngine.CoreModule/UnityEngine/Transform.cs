// Mirrors: UnityCsReference 2022.3 Runtime/Transform/ScriptBindings/Transform.bindings.cs (position, localPosition,
// rotation, localRotation, localScale, parent, SetParent(Transform, bool), localToWorldMatrix, TransformPoint,
// InverseTransformPoint, InverseTransformDirection, InverseTransformVector, LookAt(Vector3), enumeration).
// Written for the .NET stand-in: the hierarchy and the transforms are computed in C# (Unity does it natively) from
// each Transform's local position, rotation and scale; the world matrix is parent matrix x TRS(local).
using System.Collections;
using System.Collections.Generic;

namespace UnityEngine
{
    /// <summary>Position, rotation and scale of a GameObject, in a hierarchy.</summary>
    public partial class Transform : Component, IEnumerable
    {
        Vector3 m_LocalPosition = Vector3.zero;
        Quaternion m_LocalRotation = Quaternion.identity;
        Vector3 m_LocalScale = Vector3.one;
        Transform m_Parent;
        readonly List<Transform> m_Children = new List<Transform>();

        protected Transform()
        {
        }

        public Vector3 localPosition { get => m_LocalPosition; set => m_LocalPosition = value; }
        public Quaternion localRotation { get => m_LocalRotation; set => m_LocalRotation = value; }
        public Vector3 localScale { get => m_LocalScale; set => m_LocalScale = value; }

        public Vector3 position
        {
            get => localToWorldMatrix.MultiplyPoint3x4(Vector3.zero);
            set => m_LocalPosition = m_Parent == null ? value : m_Parent.InverseTransformPoint(value);
        }

        public Quaternion rotation
        {
            get => m_Parent == null ? m_LocalRotation : m_Parent.rotation * m_LocalRotation;
            set => m_LocalRotation = m_Parent == null ? value : Quaternion.InverseUnit(m_Parent.rotation) * value;
        }

        public Transform parent
        {
            get => m_Parent;
            set => SetParent(value, true);
        }

        public void SetParent(Transform parent, bool worldPositionStays)
        {
            Vector3 worldPosition = position;
            Quaternion worldRotation = rotation;
            DetachFromParent();
            m_Parent = parent;
            parent?.m_Children.Add(this);
            if (worldPositionStays)
            {
                // Position and rotation are kept exactly; scale only where the parents' scale allows (as Unity).
                position = worldPosition;
                rotation = worldRotation;
            }
        }

        public Matrix4x4 localToWorldMatrix
        {
            get
            {
                Matrix4x4 local = Matrix4x4.TranslationRotationScale(m_LocalPosition, m_LocalRotation, m_LocalScale);
                return m_Parent == null ? local : m_Parent.localToWorldMatrix * local;
            }
        }

        internal Matrix4x4 worldToLocalMatrix => localToWorldMatrix.Inverted();

        public Vector3 TransformPoint(Vector3 position) => localToWorldMatrix.MultiplyPoint3x4(position);

        public Vector3 InverseTransformPoint(Vector3 position) => worldToLocalMatrix.MultiplyPoint3x4(position);

        /// <summary>World to local, rotation only (not affected by scale or position).</summary>
        public Vector3 InverseTransformDirection(Vector3 direction) => Quaternion.InverseUnit(rotation) * direction;

        /// <summary>World to local, rotation and scale (not affected by position).</summary>
        public Vector3 InverseTransformVector(Vector3 vector) => worldToLocalMatrix.MultiplyVector(vector);

        public void LookAt(Vector3 worldPosition) => LookAt(worldPosition, Vector3.up);

        /// <summary>Rotates so that forward (+z) points at <paramref name="worldPosition"/>, up as close to
        /// <paramref name="worldUp"/> as possible.</summary>
        internal void LookAt(Vector3 worldPosition, Vector3 worldUp)
        {
            Vector3 forward = (worldPosition - position).normalized;
            if (forward.sqrMagnitude == 0F)
                return;
            Vector3 right = Vector3.Cross(worldUp, forward).normalized;
            if (right.sqrMagnitude == 0F)
                right = Vector3.Cross(Vector3.forward, forward).normalized;
            Vector3 up = Vector3.Cross(forward, right);
            rotation = FromBasis(right, up, forward);
        }

        static Quaternion FromBasis(Vector3 x, Vector3 y, Vector3 z)
        {
            // Shepperd's method on the rotation matrix with columns x, y, z.
            float trace = x.x + y.y + z.z;
            if (trace > 0F)
            {
                float s = (float)System.Math.Sqrt(trace + 1.0) * 2F;
                return new Quaternion((y.z - z.y) / s, (z.x - x.z) / s, (x.y - y.x) / s, 0.25F * s);
            }
            if (x.x > y.y && x.x > z.z)
            {
                float s = (float)System.Math.Sqrt(1.0 + x.x - y.y - z.z) * 2F;
                return new Quaternion(0.25F * s, (y.x + x.y) / s, (z.x + x.z) / s, (y.z - z.y) / s);
            }
            if (y.y > z.z)
            {
                float s = (float)System.Math.Sqrt(1.0 + y.y - x.x - z.z) * 2F;
                return new Quaternion((y.x + x.y) / s, 0.25F * s, (z.y + y.z) / s, (z.x - x.z) / s);
            }
            float t = (float)System.Math.Sqrt(1.0 + z.z - x.x - y.y) * 2F;
            return new Quaternion((z.x + x.z) / t, (z.y + y.z) / t, 0.25F * t, (x.y - y.x) / t);
        }

        public IEnumerator GetEnumerator() => m_Children.ToArray().GetEnumerator();

        internal Transform[] ChildrenCopy() => m_Children.ToArray();

        internal void DetachFromParent()
        {
            m_Parent?.m_Children.Remove(this);
            m_Parent = null;
        }
    }
}
