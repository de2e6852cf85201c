//! Action requests from assistive technology, as widgets receive them.

use accesskit::{ActionData, ActionRequest};

use crate::geom::Rect;

/// An assistive-technology request for one widget, delivered to
/// [`Widget::on_access_action`](crate::Widget::on_access_action).
///
/// A widget should respond exactly as it does to the equivalent pointer or
/// keyboard input — same state change, same [`Action`](crate::Action)s
/// emitted — and call [`EventCtx::set_handled`](crate::EventCtx::set_handled)
/// when it did. Advertise what it supports with
/// `accesskit::Node::add_action` in [`Widget::accessibility`](crate::Widget::accessibility).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum AccessAction {
    /// The default action (what a click does). Default handler: `on_activate`.
    Click,
    /// Take keyboard focus. Default handler: request focus if it accepts focus.
    Focus,
    /// Give up keyboard focus. Default handler: resign focus if focused.
    Blur,
    /// Open (a dropdown's list, a tree item).
    Expand,
    /// Close what [`AccessAction::Expand`] opened.
    Collapse,
    /// Step a range control up by its step.
    Increment,
    /// Step a range control down by its step.
    Decrement,
    /// Set the value from text (a text field's whole text, or a number written
    /// out for a range control).
    SetValue(String),
    /// Set a range control's numeric value, in the widget's own units.
    SetNumericValue(f64),
    /// Replace the selected text (or insert at the caret) of a text field.
    ReplaceSelectedText(String),
    /// Make `rect` (canvas texels, the requested widget's rect at the time of
    /// delivery) visible. Delivered to the requested widget, then to each of
    /// its ancestors in turn (scroll containers scroll; others ignore it).
    ScrollIntoView {
        /// The rect to reveal, canvas texels.
        rect: Rect,
    },
}

impl AccessAction {
    /// The action a request asks for; `None` for actions diegetic does not
    /// route and for requests missing the data their action needs.
    /// `ScrollIntoView` gets an empty rect here; the `Ui` fills it in.
    pub fn from_request(request: &ActionRequest) -> Option<Self> {
        use accesskit::Action as A;
        let text = || match &request.data {
            Some(ActionData::Value(v)) => Some(v.to_string()),
            _ => None,
        };
        Some(match request.action {
            A::Click => Self::Click,
            A::Focus => Self::Focus,
            A::Blur => Self::Blur,
            A::Expand => Self::Expand,
            A::Collapse => Self::Collapse,
            A::Increment => Self::Increment,
            A::Decrement => Self::Decrement,
            A::SetValue => match &request.data {
                Some(ActionData::Value(v)) => Self::SetValue(v.to_string()),
                Some(ActionData::NumericValue(v)) if v.is_finite() => Self::SetNumericValue(*v),
                _ => return None,
            },
            A::ReplaceSelectedText => Self::ReplaceSelectedText(text()?),
            A::ScrollIntoView => Self::ScrollIntoView { rect: Rect::ZERO },
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use accesskit::{Action, NodeId, TreeId};

    use super::*;

    fn req(action: Action, data: Option<ActionData>) -> ActionRequest {
        ActionRequest {
            action,
            target_tree: TreeId::ROOT,
            target_node: NodeId(1),
            data,
        }
    }

    #[test]
    fn set_value_needs_usable_data() {
        assert_eq!(
            AccessAction::from_request(&req(Action::SetValue, None)),
            None
        );
        let nan = Some(ActionData::NumericValue(f64::NAN));
        assert_eq!(
            AccessAction::from_request(&req(Action::SetValue, nan)),
            None
        );
        let v = Some(ActionData::NumericValue(0.5));
        assert_eq!(
            AccessAction::from_request(&req(Action::SetValue, v)),
            Some(AccessAction::SetNumericValue(0.5))
        );
        let t = Some(ActionData::Value("hi".into()));
        assert_eq!(
            AccessAction::from_request(&req(Action::ReplaceSelectedText, t)),
            Some(AccessAction::ReplaceSelectedText("hi".into()))
        );
        assert_eq!(
            AccessAction::from_request(&req(Action::ShowContextMenu, None)),
            None
        );
    }
}
