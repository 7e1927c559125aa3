;;; eglot-test.el --- Emacs batch test: rcl-mode + eglot + the real rcl-lsp -*- lexical-binding: t; -*-
;; Run by run.sh: emacs --batch -l eglot-test.el (not -Q: Debian's site-start loads elpa-eglot).
;; Environment: RCL_LSP, RCLC, RCL_SOURCE_DIR, RCL_TEST_DIR.

(require 'cl-lib)
(require 'json)

(defvar rcl-test-passed 0)
(defvar rcl-test-failed 0)
(defun rcl-test-check (name ok &optional detail)
  (if ok
      (progn (cl-incf rcl-test-passed) (princ (format "ok - %s\n" name)))
    (cl-incf rcl-test-failed)
    (princ (format "not ok - %s\n" name))
    (when detail (princ (format "  %s\n" detail)))))

(defun rcl-test-code-and-message (text)
  "\"[CODE] first line of the message\" from eglot's \"SOURCE [CODE]: MESSAGE\"."
  (let ((first (car (split-string text "\n"))))
    (if (string-match "\\`\\(?:[^ []+ \\)?\\[\\([^]]*\\)\\]: \\(.*\\)" first)
        (format "[%s] %s" (match-string 1 first) (match-string 2 first))
      first)))

(defun rcl-test-env (name)
  (or (getenv name) (error "eglot-test: $%s is not set" name)))

(let* ((lsp (rcl-test-env "RCL_LSP"))
       (rclc (rcl-test-env "RCLC"))
       (src (rcl-test-env "RCL_SOURCE_DIR"))
       (work (rcl-test-env "RCL_TEST_DIR"))
       (program (expand-file-name "fetch_bottle_llm.rcl" work)))
  (add-to-list 'load-path (expand-file-name "editor-clients/emacs" src))
  (require 'rcl-mode)
  (require 'eglot)
  (require 'flymake)
  (setq rcl-lsp-command (list lsp))
  (copy-file (expand-file-name "examples/programs/fetch_bottle_llm.rcl" src) program t)
  (condition-case err
      (let* ((json (with-temp-buffer
                     (call-process rclc nil t nil "check" "--format" "json" program)
                     (goto-char (point-min))
                     (json-parse-buffer :object-type 'alist)))
             (expected (mapcar (lambda (d) (list (alist-get 'line d)
                                                 (format "[%s] %s" (alist-get 'code d) (alist-get 'message d))))
                               (append (alist-get 'diagnostics json) nil))))
        (find-file program)
        (rcl-test-check "rcl-mode is on for .rcl" (eq major-mode 'rcl-mode) major-mode)
        (rcl-test-check "comment-start is \"# \"" (equal comment-start "# "))
        ;; Indentation after ':' (in a scratch buffer).
        (with-temp-buffer
          (rcl-mode)
          (insert "if x:\nsay 1;\nelse:\nsay 2;\n")
          (indent-region (point-min) (point-max))
          (rcl-test-check "indent after ':' and back for else"
                          (equal (buffer-string) "if x:\n    say 1;\nelse:\n    say 2;\n")
                          (buffer-string)))
        (apply #'eglot (eglot--guess-contact))
        (let ((deadline (+ (float-time) 20)) got)
          (while (and (< (float-time) deadline)
                      (progn
                        (setq got (mapcar (lambda (d)
                                            (list (line-number-at-pos (flymake-diagnostic-beg d))
                                                  (rcl-test-code-and-message (flymake-diagnostic-text d))))
                                          (flymake-diagnostics)))
                        (not (= (length got) (length expected)))))
            (flymake-start)
            (accept-process-output nil 0.05))
          (rcl-test-check (format "eglot diagnostics arrive (%d)" (length got)) (> (length got) 0))
          (let ((norm (lambda (l) (sort (mapcar (lambda (x) (format "%s %s" (car x) (cadr x))) l) #'string<))))
            (rcl-test-check "lines, codes and messages equal rclc check --format json"
                            (equal (funcall norm got) (funcall norm expected))
                            (format "emacs: %S\nrclc: %S" (funcall norm got) (funcall norm expected)))))
        (ignore-errors (eglot-shutdown (eglot-current-server))))
    (error (rcl-test-check "the test ran to the end" nil (error-message-string err))))
  (princ (format "%d passed, %d failed\n" rcl-test-passed rcl-test-failed))
  (kill-emacs (if (and (= rcl-test-failed 0) (> rcl-test-passed 0)) 0 1)))
