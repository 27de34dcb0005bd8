// Mirrors: UnityCsReference 2022.3 Editor/Mono/MenuItem.cs (MenuItem(string), MenuItem(string, bool),
// MenuItem(string, bool, int); menuItem, validate, priority).
// Written for the .NET stand-in: an attribute only, no menu.
using System;

namespace UnityEditor
{
    [AttributeUsage(AttributeTargets.Method, AllowMultiple = true)]
    public sealed class MenuItem : Attribute
    {
        public MenuItem(string itemName) : this(itemName, false) {}

        public MenuItem(string itemName, bool isValidateFunction)
            : this(itemName, isValidateFunction, itemName.StartsWith("GameObject/Create Other") ? 10 : 1000) {}

        public MenuItem(string itemName, bool isValidateFunction, int priority)
        {
            menuItem = itemName;
            validate = isValidateFunction;
            this.priority = priority;
        }

        public string menuItem;
        public bool validate;
        public int priority;
    }
}
