// Mirrors: UnityCsReference 2022.3 Runtime/Export/Scripting/Attributes.cs (DisallowMultipleComponent,
// RequireComponent, AddComponentMenu, CreateAssetMenuAttribute, HideInInspector, HelpURLAttribute).
// Written for the .NET stand-in; the [RequiredByNativeCode]/[UsedByNativeCode] markers are left out.
using System;

namespace UnityEngine
{
    [AttributeUsage(AttributeTargets.Class, Inherited = false)]
    public sealed class DisallowMultipleComponent : Attribute {}

    [AttributeUsage(AttributeTargets.Class, AllowMultiple = true)]
    public sealed class RequireComponent : Attribute
    {
        public Type m_Type0;
        public Type m_Type1;
        public Type m_Type2;

        public RequireComponent(Type requiredComponent) { m_Type0 = requiredComponent; }
        public RequireComponent(Type requiredComponent, Type requiredComponent2) { m_Type0 = requiredComponent; m_Type1 = requiredComponent2; }

        public RequireComponent(Type requiredComponent, Type requiredComponent2, Type requiredComponent3)
        {
            m_Type0 = requiredComponent;
            m_Type1 = requiredComponent2;
            m_Type2 = requiredComponent3;
        }
    }

    public sealed class AddComponentMenu : Attribute
    {
        readonly string m_AddComponentMenu;
        readonly int m_Ordering;

        public AddComponentMenu(string menuName) { m_AddComponentMenu = menuName; m_Ordering = 0; }
        public AddComponentMenu(string menuName, int order) { m_AddComponentMenu = menuName; m_Ordering = order; }

        public string componentMenu => m_AddComponentMenu;
        public int componentOrder => m_Ordering;
    }

    [AttributeUsage(AttributeTargets.Class, AllowMultiple = false, Inherited = false)]
    public sealed class CreateAssetMenuAttribute : Attribute
    {
        public string menuName { get; set; }
        public string fileName { get; set; }
        public int order { get; set; }
    }

    public sealed class HideInInspector : Attribute {}

    [AttributeUsage(AttributeTargets.Class, AllowMultiple = false)]
    public class HelpURLAttribute : Attribute
    {
        readonly string m_Url;

        public HelpURLAttribute(string url) { m_Url = url; }

        public string URL => m_Url;
    }
}
