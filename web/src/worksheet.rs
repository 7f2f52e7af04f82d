//! A lesson's printable worksheet: one HTML page (A4 or Letter, print styles inline, no script,
//! nothing to download) with the lesson's predict and try steps and its questions, with room to
//! write; the teacher's copy adds, on a second page, the explanation, the goals and the expected
//! answers (the student's sheet keeps the explanation back, as the page does until they tried).
//! The page's "For teachers" panel saves it; a browser prints it (Ctrl-P).

use crate::lesson::Lesson;

/// Who the worksheet is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Copy {
    /// The student's sheet: steps and questions with room for answers.
    Student,
    /// The teacher's: the student's sheet, then the goals and expected answers.
    Teacher,
}

/// The file name a worksheet of `lesson` is saved under.
pub fn file_name(lesson: Lesson, copy: Copy) -> String {
    match copy {
        Copy::Student => format!("rotorlab-worksheet-{}.html", lesson.id()),
        Copy::Teacher => format!("rotorlab-worksheet-{}-answers.html", lesson.id()),
    }
}

/// The worksheet of `lesson` as a standalone HTML page; `link` is the page address (or link
/// fragment) that opens the lesson as the worksheet describes it.
pub fn html(lesson: Lesson, copy: Copy, link: &str) -> String {
    let spec = lesson.spec();
    let title = escape(lesson.title());
    let mut out = String::with_capacity(8 * 1024);
    out.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    out.push_str(&format!("<title>RotorLab worksheet: {title}</title>\n"));
    out.push_str(STYLE);
    out.push_str("</head>\n<body>\n<main class=\"sheet\">\n");
    out.push_str(&format!(
        "<header><h1>{title}</h1><p class=\"meta\">RotorLab worksheet · Name: \
         <span class=\"blank\"></span> Date: <span class=\"blank short\"></span></p>\n\
         <p class=\"meta\">Open RotorLab and add <code>{}</code> to its address</p></header>\n",
        escape(link)
    ));
    out.push_str("<ol class=\"steps\">\n");
    for (k, (head, prompt)) in [("Predict", "My prediction:"), ("Try", "What I saw:")]
        .into_iter()
        .enumerate()
    {
        out.push_str(&format!(
            "<li><h2>{head}</h2><p>{}</p><p class=\"write\">{prompt}</p>\
             <div class=\"lines\"></div></li>\n",
            escape(&lesson.step_body(k))
        ));
    }
    out.push_str("</ol>\n<h2>Questions</h2>\n<ol class=\"questions\">\n");
    for (q, _) in spec.teacher.questions {
        out.push_str(&format!(
            "<li><p>{}</p><div class=\"lines\"></div></li>\n",
            escape(q)
        ));
    }
    out.push_str("</ol>\n</main>\n");
    if copy == Copy::Teacher {
        out.push_str("<main class=\"sheet answers\">\n");
        out.push_str(&format!(
            "<header><h1>{title}: for the teacher</h1></header>\n<h2>Goals</h2>\n<p>{}</p>\n\
             <h2>Explain</h2>\n<p>{}</p>\n<h2>Expected answers</h2>\n<ol class=\"questions\">\n",
            escape(spec.teacher.goals),
            escape(&lesson.step_body(2))
        ));
        for (q, a) in spec.teacher.questions {
            out.push_str(&format!(
                "<li><p><strong>{}</strong></p><p>{}</p></li>\n",
                escape(q),
                escape(a)
            ));
        }
        out.push_str("</ol>\n</main>\n");
    }
    out.push_str("</body>\n</html>\n");
    out
}

/// The print styles: one sheet per page, room to write, no colours that a printer wastes ink on.
const STYLE: &str = "<style>
@page { size: auto; margin: 15mm; }
body { font: 11pt/1.4 system-ui, sans-serif; color: #000; background: #fff; margin: 0; }
.sheet { max-width: 180mm; margin: 0 auto; padding: 8mm 0; }
.answers { break-before: page; }
h1 { font-size: 16pt; margin: 0 0 2mm; }
h2 { font-size: 12pt; margin: 4mm 0 1mm; }
.meta { margin: 0 0 1mm; font-size: 10pt; }
.blank { display: inline-block; width: 60mm; border-bottom: 1px solid #000; }
.blank.short { width: 30mm; }
ol { padding-left: 6mm; margin: 0; }
li { break-inside: avoid; margin-bottom: 2mm; }
li p { margin: 0 0 1mm; }
.write { font-style: italic; }
.lines { height: 16mm; background: repeating-linear-gradient(#fff 0 7mm, #999 7mm 7.3mm); }
code { font-size: 9pt; word-break: break-all; }
</style>
";

/// `text` with the characters that mean something in HTML escaped.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping_leaves_no_markup() {
        assert_eq!(
            escape("a < b & \"c\" > 'd'"),
            "a &lt; b &amp; &quot;c&quot; &gt; &#39;d&#39;"
        );
        assert_eq!(escape("Ω² ≈ 1 + e·S/I"), "Ω² ≈ 1 + e·S/I");
    }

    #[test]
    fn the_student_sheet_has_every_question_and_no_answer() {
        for lesson in Lesson::all() {
            let notes = &lesson.spec().teacher;
            let student = html(lesson, Copy::Student, "#lesson=x&a=<b>");
            let teacher = html(lesson, Copy::Teacher, "#lesson=x");
            assert!(student.contains(&escape(lesson.title())), "{lesson:?}");
            assert!(student.contains("#lesson=x&amp;a=&lt;b&gt;"), "{lesson:?}");
            for (q, a) in notes.questions {
                assert!(student.contains(&escape(q)), "{lesson:?}: {q}");
                assert!(teacher.contains(&escape(q)), "{lesson:?}: {q}");
                assert!(
                    !student.contains(&escape(a)),
                    "{lesson:?}: answer on the student sheet"
                );
                assert!(teacher.contains(&escape(a)), "{lesson:?}: {a}");
            }
            assert!(!student.contains(&escape(notes.goals)) || notes.goals.is_empty());
            assert!(teacher.contains(&escape(notes.goals)));
            // The explanation waits for the teacher's copy, as the page keeps it back.
            let explain = escape(&lesson.step_body(2));
            assert!(
                !student.contains(&explain) && teacher.contains(&explain),
                "{lesson:?}"
            );
            assert!(student.contains(&escape(&lesson.step_body(0))));
            // Balanced: every element opened is closed (the sheet prints as laid out).
            for tag in ["main", "ol", "li", "p", "h1", "h2", "header"] {
                let open = teacher.matches(&format!("<{tag}>")).count()
                    + teacher.matches(&format!("<{tag} ")).count();
                let close = teacher.matches(&format!("</{tag}>")).count();
                assert_eq!(open, close, "{lesson:?}: <{tag}>");
            }
        }
    }

    #[test]
    fn file_names_name_the_lesson_and_the_copy() {
        let l = Lesson::default();
        assert_eq!(
            file_name(l, Copy::Student),
            format!("rotorlab-worksheet-{}.html", l.id())
        );
        assert!(file_name(l, Copy::Teacher).ends_with("-answers.html"));
    }
}
