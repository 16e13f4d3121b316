using System;
using System.Collections.Generic;
using System.Reflection;
using UnityEngine;
using UnityEngine.Emulation;
using Object = UnityEngine.Object;

namespace UnityEditor
{
    // A copy of an object's serialized fields (by their serialized names: the script's field names, URP's m_*
    // names in the stand-in): properties read and write the copy, ApplyModifiedProperties writes it back (and
    // marks the object dirty), Update reads the object again and drops what was not applied.
    public class SerializedObject : IDisposable
    {
        const BindingFlags k_Fields = BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.DeclaredOnly;

        readonly Object m_Target;
        readonly Dictionary<FieldInfo, object> m_Values = new Dictionary<FieldInfo, object>();
        bool m_Modified;

        public SerializedObject(Object obj)
        {
            if (obj == null) throw new ArgumentException("Object to inspect is null");
            m_Target = obj;
            Update();
        }

        public Object targetObject => m_Target;

        internal static FieldInfo FindField(Type type, string name)
        {
            for (Type t = type; t != null && t != typeof(Object) && t != typeof(object); t = t.BaseType)
            {
                FieldInfo f = t.GetField(name, k_Fields);
                if (f != null && Serialization.IsSerialized(f)) return f;
            }
            return null;
        }

        static IEnumerable<FieldInfo> Fields(Type type)
        {
            for (Type t = type; t != null && t != typeof(Object) && t != typeof(object); t = t.BaseType)
                foreach (FieldInfo f in t.GetFields(k_Fields))
                    if (Serialization.IsSerialized(f)) yield return f;
        }

        // "field", "field.nested", "list.Array.data[2]"; null when the object has no such serialized property.
        public SerializedProperty FindProperty(string propertyPath)
        {
            if (string.IsNullOrEmpty(propertyPath)) return null;
            string[] parts = propertyPath.Split('.');
            FieldInfo field = FindField(m_Target.GetType(), parts[0]);
            if (field == null) return null;
            var property = new SerializedProperty(this, parts[0], field.FieldType, () => m_Values[field], v =>
            {
                m_Values[field] = v;
                m_Modified = true;
            });
            for (int i = 1; i < parts.Length && property != null; i++)
            {
                if (parts[i] == "Array" && i + 1 < parts.Length)
                {
                    string data = parts[++i];
                    if (data == "size") return property.ArraySizeProperty();
                    if (!data.StartsWith("data[", StringComparison.Ordinal) || !data.EndsWith("]", StringComparison.Ordinal)
                        || !int.TryParse(data.Substring(5, data.Length - 6), out int index)) return null;
                    property = property.GetArrayElementAtIndex(index);
                }
                else property = property.Relative(parts[i]);
            }
            return property;
        }

        public void Update()
        {
            m_Values.Clear();
            foreach (FieldInfo f in Fields(m_Target.GetType())) m_Values[f] = Cloning.CopyValue(f.GetValue(m_Target), f.FieldType, null);
            m_Modified = false;
        }

        // True when something was written back.
        public bool ApplyModifiedProperties()
        {
            if (!m_Modified || m_Target == null) return false;
            foreach (KeyValuePair<FieldInfo, object> p in m_Values) p.Key.SetValue(m_Target, Cloning.CopyValue(p.Value, p.Key.FieldType, null));
            m_Modified = false;
            if (m_Target is TagManagerAsset tagManager) tagManager.Apply();
            EditorUtility.SetDirty(m_Target);
            // A value changed in the Inspector: Unity calls OnValidate (Scripting Reference, MonoBehaviour.OnValidate).
            if (m_Target is MonoBehaviour m) Messages.Send(m, Messages.OnValidate);
            else if (m_Target is ScriptableObject so) ScriptableObjects.Send(so, Messages.OnValidate);
            return true;
        }

        public void Dispose() { }
    }
}
